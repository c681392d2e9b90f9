# every tools/cmd_<name>.c listed in commands.def
cli_sources = ['p2geom.c', 'cli_args.c', 'cli_out.c', 'readpts.c']
# the image subcommands: PGM/PPM always, PNG when libpng is found
cli_sources += ['image_cli.c', 'image_io.c', 'demo_image.c']
# the automatic rectification: a picture's segments, the README's pipeline
cli_sources += ['photo_segments.c', 'demo_auto.c']
png_dep = dependency('libpng', required : false)
cli_c_args = png_dep.found() ? ['-DP2_HAVE_PNG'] : []
foreach line : import('fs').read('commands.def').split('\n')
  if line.startswith('P2_COMMAND(')
    cli_sources += 'cmd_' + line.substring(11).split(',')[0] + '.c'
  endif
endforeach

# Installed, the program finds the library it was installed with through
# a run path relative to itself ($ORIGIN/../lib/<multiarch>), so that no
# LD_LIBRARY_PATH is needed for any prefix, nor with DESTDIR.
cli_libdir = get_option('libdir')
cli_bindir = get_option('bindir')
if cli_libdir.startswith(get_option('prefix') + '/')
  cli_libdir = cli_libdir.substring(get_option('prefix').length() + 1)
endif
if cli_bindir.startswith(get_option('prefix') + '/')
  cli_bindir = cli_bindir.substring(get_option('prefix').length() + 1)
endif
cli_up = ''
foreach part : cli_bindir.split('/')
  if part != '' and part != '.'
    cli_up += '../'
  endif
endforeach
cli_rpath = cli_libdir.startswith('/') ? cli_libdir : '$ORIGIN/' + cli_up + cli_libdir

p2geom_cli = executable('p2geom', cli_sources,
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep, png_dep],
  c_args : cli_c_args,
  install_rpath : cli_rpath,
  install : true)

# ldconfig after an install as root (meson 1.0 runs none)
if host_machine.system() == 'linux'
  meson.add_install_script('ldconfig.sh')
endif
