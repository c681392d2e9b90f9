# Benchmarks: programs, never tests.  `ninja -C build bench` builds them;
# bench/README.md says how to run them and read their figures.
bench_targets = []

# estimation (bench_estimate: scaling and memory; the OpenCV comparison
# when OpenCV is found)
bench_targets += executable('bench_estimate', 'bench_estimate.c',
  dependencies : [p2geom_dep, m_dep],
  build_by_default : false)
opencv_dep = dependency('opencv4', required : false)
if opencv_dep.found() and add_languages('cpp', required : false, native : false)
  bench_targets += executable('bench_estimate_opencv', 'bench_estimate_opencv.cpp',
    dependencies : [p2geom_dep, opencv_dep, m_dep],
    override_options : ['cpp_std=c++11'],
    build_by_default : false)
endif

# refinement (bench_refine: every cost at n = 10^3..10^5; the comparison
# with cv::findHomography(..., 0) when OpenCV is found)
bench_targets += executable('bench_refine', 'bench_refine.c',
  dependencies : [p2geom_dep, m_dep],
  build_by_default : false)
if opencv_dep.found() and add_languages('cpp', required : false, native : false)
  bench_targets += executable('bench_refine_opencv', 'bench_refine_opencv.cpp',
    dependencies : [p2geom_dep, opencv_dep, m_dep],
    override_options : ['cpp_std=c++11'],
    build_by_default : false)
endif
