cunit_dep = dependency('cunit')

# every tests/test_<name>.c listed in suites.def
suite_names = []
foreach line : import('fs').read('suites.def').split('\n')
  if line.startswith('P2_SUITE(')
    suite_names += line.substring(9, -1)
  endif
endforeach

suite_sources = []
foreach s : suite_names
  suite_sources += 'test_' + s + '.c'
endforeach

runner = executable('runner',
  ['runner.c'] + suite_sources,
  include_directories : inc,
  # threads: the robust suite runs one estimate from two threads at once
  dependencies : [p2geom_dep, cunit_dep, m_dep, dependency('threads')])

foreach s : suite_names
  test('cunit-' + s, runner, args : [s], suite : 'cunit', timeout : 300)
endforeach

# The hidden helpers, through the same runner linked against the static
# archive: the vector kernels of p2_map_points against its portable loop,
# and the private SVD door and streaming QR (src/svd.h); the DLT driver's
# selections and the conditioning object (src/estimate_dlt.h).
internal_runner = executable('internal_runner',
  ['runner.c', 'map_kernels.c', 'internal_svd.c', 'internal_dlt.c',
   'test_warp_simd.c'],
  c_args : ['-DP2_SUITES_DEF="internal_suites.def"'],
  include_directories : inc,
  dependencies : [p2geom_static_dep, cunit_dep, m_dep])
foreach s : ['map_kernels', 'svd_internal', 'dlt_internal', 'warp_simd']
  test('internal-' + s, internal_runner, args : [s], suite : 'cunit')
endforeach

# The C suite on the portable path (src/cpu.h): every vector level taken
# away, whatever the machine has.  `meson test --setup portable --suite
# cunit` (.ci/run runs it after the ordinary run).
add_test_setup('portable', env : {'P2GEOM_DISABLE' : 'avx512,avx2'})

# The whole runner again with each LAPACK provider Debian ships loaded in
# front of whatever the alternatives system points at.
multiarch = run_command(cc, '-print-multiarch', check : false).stdout().strip()
lapack_providers = {
  'reference' : '/usr/lib' / multiarch / 'lapack:' + '/usr/lib' / multiarch / 'blas',
  'openblas' : '/usr/lib' / multiarch / 'openblas-pthread',
}
foreach name, dirs : lapack_providers
  if import('fs').is_dir(dirs.split(':')[0])
    test('cunit-all-' + name + '-lapack', runner,
      env : {'LD_LIBRARY_PATH' : dirs},
      suite : 'lapack', timeout : 600)
  endif
endforeach

sh = find_program('sh')
python3 = find_program('python3')
mandoc = find_program('mandoc', required : false)

test('man-lint', sh,
  args : [files('check_man.sh'), meson.project_source_root() / 'man'],
  suite : 'docs')

# every EXAMPLES display compiles without a warning as C99 and C++11
test('man-examples', sh,
  args : [files('check_man_examples.sh'), meson.project_source_root()],
  timeout : 120,
  suite : 'docs')

test('errors-documented', python3,
  args : [files('check_errors_documented.py'),
          '--source-root', meson.project_source_root()],
  suite : 'docs')

# the walk test of src/ (src/README.md, whose table it reads): each file
# in one layer, internal.h in every source, no circle and nothing upward,
# of includes and (nm of the static archive's objects) of calls
test('layers', python3,
  args : [files('check_layers.py'), '--source-root', meson.project_source_root(),
          '--archive', p2geom_lib.get_static_lib().full_path()],
  depends : p2geom_lib.get_static_lib(),
  suite : 'docs')

test('symbols', python3,
  args : [files('check_symbols.py'),
          '--lib', p2geom_lib.get_shared_lib().full_path(),
          '--source-root', meson.project_source_root()],
  depends : p2geom_lib.get_shared_lib(),
  suite : 'abi')

# NaN, Inf, bad tolerances and NULL in every argument of every exported
# status function, and untouched outputs on failure, through ctypes
test('contract', python3,
  args : [files('check_contract.py'),
          '--lib', p2geom_lib.get_shared_lib().full_path(),
          '--header', meson.project_source_root() / 'include' / 'p2geom.h'],
  depends : p2geom_lib.get_shared_lib(),
  suite : 'abi',
  timeout : 120)

test('cli-hierarchy', sh,
  args : [files('check_cli_hierarchy.sh'), p2geom_cli.full_path()],
  depends : p2geom_cli,
  suite : 'cli')

test('cli-estimate', sh,
  args : [files('check_cli_estimate.sh'), p2geom_cli.full_path()],
  depends : p2geom_cli,
  suite : 'cli')

test('cli-camera', sh,
  args : [files('check_cli_camera.sh'), p2geom_cli.full_path()],
  depends : p2geom_cli,
  suite : 'cli')

# --help, --version, --json, the number grammar and checked writes of every
# subcommand in tools/commands.def
test('cli-common', sh,
  args : [files('check_cli_common.sh'), p2geom_cli.full_path(),
          meson.project_source_root()],
  depends : p2geom_cli,
  suite : 'cli')
# p2geom rectify, warp and demo --image; the README's pictures in docs/ are
# what the demo draws
test('cli-image', sh,
  args : [files('check_cli_image.sh'), p2geom_cli.full_path()],
  depends : p2geom_cli,
  suite : 'cli')
# p2geom segments
test('cli-segments', sh,
  args : [files('check_cli_segments.sh'), p2geom_cli.full_path()],
  depends : p2geom_cli,
  suite : 'cli')
# the picture files: readers of corrupt, truncated and huge-declared PNG,
# JPEG and PGM/PPM, the atomic writer, --border/--fill/--max-pixels
# (jpeg_writer: the progressive and arithmetic-coded JPEGs of the cases)
if png_dep.found() and jpeg_dep.found()
  jpeg_writer = executable('jpeg_writer', 'jpeg_writer.c', dependencies : jpeg_dep)
  test('cli-files', sh,
    args : [files('check_cli_files.sh'), p2geom_cli.full_path()],
    env : ['P2_JPEG_WRITER=' + jpeg_writer.full_path()],
    depends : [p2geom_cli, jpeg_writer],
    suite : 'cli')
  # seeded mutants of a PNG, a JPEG and a PGM/PPM: refused or read, never
  # a crash, a hang, a sanitizer report or a file left
  test('cli-mutants', python3,
    args : [files('check_cli_mutants.py'), p2geom_cli.full_path()],
    env : ['P2_JPEG_WRITER=' + jpeg_writer.full_path()],
    depends : [p2geom_cli, jpeg_writer],
    suite : 'cli',
    timeout : 300)
endif
# every reference to the book in man/ and docs/ is cited as "HZ ...", and
# every page's .Os is the current version
test('citations', python3,
  args : [files('check_citations.py'), '--source-root', meson.project_source_root(),
          '--version', meson.project_version()],
  suite : 'docs')
test('citations-self-test', python3,
  args : [files('check_citations.py'), '--self-test'],
  suite : 'docs')
test('docs-images', python3,
  args : [files('check_docs_images.py'), '--cli', p2geom_cli.full_path(),
          '--docs', meson.project_source_root() / 'docs'],
  depends : p2geom_cli,
  suite : 'docs')

abidiff = find_program('abidiff', required : false)
test('abi-baseline', sh,
  args : [files('check_abi.sh'), meson.project_source_root(),
          p2geom_lib.get_shared_lib().full_path()],
  depends : p2geom_lib.get_shared_lib(),
  suite : 'abi')

# the header compiles as C++11 and a C++ program links the library
if add_languages('cpp', required : false, native : false)
  cxx_prog = executable('cxx_link', 'cxx_link.cpp',
    include_directories : inc,
    dependencies : p2geom_dep,
    override_options : ['cpp_std=c++11', 'warning_level=3', 'werror=true'])
  test('cxx-link', cxx_prog, suite : 'abi')
endif

test('install-pkgconfig-ctypes', sh,
  args : [files('check_install.sh'), meson.project_build_root(),
          meson.project_source_root()],
  # everything `meson install` copies, or a fresh `meson test` fails here
  depends : [p2geom_lib.get_shared_lib(), p2geom_lib.get_static_lib(), p2geom_cli],
  suite : 'install',
  is_parallel : false,
  timeout : 300)


# ---- hardening: fuzz table, corpus replay, libFuzzer target (tests/fuzz) ----
subdir('fuzz')
# many threads on shared inputs, bit for bit against one (TSan in .ci/run)
thread_check = executable('thread_check', 'thread_check.c',
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep, dependency('threads')])
test('threads', thread_check, args : ['8', '5'], suite : 'threads', timeout : 300)
# ---- end hardening ----

# find_package(p2geom) of the installed CMake files (tests/check_cmake.sh)
test('install-cmake', sh,
  args : [files('check_cmake.sh'), meson.project_build_root(),
          meson.project_source_root()],
  depends : [p2geom_lib.get_shared_lib(), p2geom_lib.get_static_lib(), p2geom_cli],
  suite : 'install',
  is_parallel : false,
  timeout : 300)

# src/status_rules.c is what tests/gen_rules.py makes of the ERRORS sections
test('status-rules', python3,
  args : [files('gen_rules.py'), '--check'],
  suite : 'docs')

# debian/libp2geom1.symbols is what debian/gen-symbols makes of the map
test('debian-symbols', python3,
  args : [files('check_debian_symbols.py'), '--source-root', meson.project_source_root()],
  suite : 'abi')
