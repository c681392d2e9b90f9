# every tools/cmd_<name>.c listed in commands.def
cli_sources = ['p2geom.c', 'readpts.c']
# the image subcommands: PGM/PPM always, PNG when libpng is found
cli_sources += ['image_cli.c', 'image_io.c', 'demo_image.c']
png_dep = dependency('libpng', required : false)
cli_c_args = png_dep.found() ? ['-DP2_HAVE_PNG'] : []
foreach line : import('fs').read('commands.def').split('\n')
  if line.startswith('P2_COMMAND(')
    cli_sources += 'cmd_' + line.substring(11).split(',')[0] + '.c'
  endif
endforeach

p2geom_cli = executable('p2geom', cli_sources,
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep, png_dep],
  c_args : cli_c_args,
  install : true)
