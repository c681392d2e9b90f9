project('p2geom', 'c',
  version : '1.2.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : [
    'c_std=c99',
    'warning_level=3',          # -Wall -Wextra -Wpedantic
    'buildtype=debugoptimized', # -O2 -g: abidw needs the debug information
    'default_library=both',
  ])

# ABI and version rules
#   P2_VERSION_MAJOR/MINOR/MICRO in include/p2geom.h and project(version:)
#   move together.
#   - MICRO: a fix that changes no declaration.
#   - MINOR: symbols added; they go in a new node P2GEOM_1.<minor> of
#     src/libp2geom.map; abi/libp2geom.abi is regenerated (abi/update).
#   - MAJOR: a symbol removed or a frozen struct or prototype changed; the
#     soversion below becomes the new major, and the changelog says why.
soversion = 1

cc = meson.get_compiler('c')
m_dep = cc.find_library('m', required : false)
lapacke_dep = dependency('lapacke')

add_project_arguments('-D_POSIX_C_SOURCE=200809L', language : 'c')

inc = include_directories('include')
install_headers('include/p2geom.h')

subdir('src')
subdir('tools')
subdir('bindings/python')
subdir('tests')
subdir('bench')
if bench_targets.length() > 0
  alias_target('bench', bench_targets) # ninja -C build bench
endif

install_subdir('man/man3', install_dir : get_option('mandir'))
install_subdir('man/man1', install_dir : get_option('mandir'))

pkg = import('pkgconfig')
pkg.generate(p2geom_lib,
  name : 'p2geom',
  description : 'Geometry of the projective plane: points, lines, conics, homographies',
  url : 'https://p2geom.invalid/',
  requires_private : ['lapacke'],
  libraries_private : m_dep)
