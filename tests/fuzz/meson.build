# The fuzz table of every exported function, generated from the header,
# the map and the man pages (gen_harness.py); the committed corpus replayed
# by every `meson test`; the libFuzzer target with -Dfuzz=enabled (clang).
fuzz_gen = files('gen_harness.py')
fuzz_table = custom_target('fuzz_table',
  output : 'fuzz_table.c',
  input : fuzz_gen,
  command : [python3, '@INPUT@', '--source-root', meson.project_source_root(),
             '--output', '@OUTPUT@', '--depfile', '@DEPFILE@'],
  depfile : 'fuzz_table.c.d')

test('fuzz-rules', python3,
  args : [fuzz_gen, '--check', '--source-root', meson.project_source_root()],
  suite : 'fuzz')

fuzz_replay = executable('fuzz_replay',
  ['fuzz_replay.c', 'fuzz_main.c', 'fuzz_engine.c', fuzz_table],
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep])
test('fuzz-corpus', fuzz_replay,
  args : [meson.current_source_dir() / 'corpus'],
  suite : 'fuzz', timeout : 300)

if get_option('fuzz').enabled()
  if cc.get_id() != 'clang'
    error('-Dfuzz=enabled needs clang (CC=clang meson setup ...)')
  endif
  # the library's own sources, instrumented for coverage with the harness
  executable('fuzz_p2geom',
    ['fuzz_main.c', 'fuzz_engine.c', fuzz_table] + p2geom_sources,
    include_directories : inc,
    c_args : ['-DP2GEOM_BUILDING', '-fsanitize=fuzzer', '-fno-sanitize-recover=all'],
    link_args : ['-fsanitize=fuzzer'],
    dependencies : [lapacke_dep, m_dep])
endif
