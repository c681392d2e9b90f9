# Benchmarks: programs, never tests.  `ninja -C build bench` builds them;
# bench/README.md says how to run them and read their figures.
bench_targets = []

bench_targets += executable('bench_conic', 'bench_conic.c',
  include_directories : inc,
  dependencies : [p2geom_dep, lapacke_dep, m_dep],
  build_by_default : false)
