# every tools/cmd_<name>.c listed in commands.def
cli_sources = ['p2geom.c', 'readpts.c']
foreach line : import('fs').read('commands.def').split('\n')
  if line.startswith('P2_COMMAND(')
    cli_sources += 'cmd_' + line.substring(11).split(',')[0] + '.c'
  endif
endforeach

p2geom_cli = executable('p2geom', cli_sources,
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep],
  install : true)
