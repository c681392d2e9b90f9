# Benchmarks: programs, never tests.  `ninja -C build bench` builds them;
# bench/README.md says how to run them and read their figures.
bench_targets = []
