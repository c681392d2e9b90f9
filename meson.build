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
subdir('docs')   # the documentation site: ninja -C build docs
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

# CMake: find_package(p2geom) gives the imported target p2geom::p2geom
# (lib/<multiarch>/cmake/p2geom/p2geomConfig{,Version}.cmake)
cmake = import('cmake')
cmake_dir = get_option('libdir') / 'cmake' / 'p2geom'
cmake_conf = configuration_data()
foreach key, dir : {'LIBDIR' : get_option('libdir'), 'INCLUDEDIR' : get_option('includedir')}
  if dir.startswith(get_option('prefix') + '/')
    dir = dir.substring(get_option('prefix').length() + 1)
  endif
  cmake_conf.set('P2GEOM_' + key, dir)
endforeach
cmake_conf.set('P2GEOM_VERSION', meson.project_version())
cmake_conf.set('P2GEOM_SOVERSION', soversion)
cmake.configure_package_config_file(name : 'p2geom',
  input : 'cmake/p2geomConfig.cmake.in',
  configuration : cmake_conf,
  install_dir : cmake_dir)
cmake.write_basic_package_version_file(name : 'p2geom',
  version : meson.project_version(),
  compatibility : 'SameMajorVersion',
  install_dir : cmake_dir)
