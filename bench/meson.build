# Benchmarks: programs, never tests.  `ninja -C build bench` builds them;
# bench/README.md says how to run them and read their figures.
bench_targets = []

# ns per call of classification and the decompositions (hierarchy.c,
# decompose.c); also checks that they do not allocate
bench_targets += executable('bench_hierarchy', 'bench_hierarchy.c',
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep],
  build_by_default : false)
