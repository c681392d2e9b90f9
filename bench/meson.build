# Benchmarks: programs, never tests.  `ninja -C build bench` builds them;
# bench/README.md says how to run them and read their figures.
bench_targets = []

# ns per call of classification and the decompositions (hierarchy.c,
# decompose.c); also checks that they do not allocate
bench_targets += executable('bench_hierarchy', 'bench_hierarchy.c',
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep],
  build_by_default : false)

# the 3x3 routines, points and lines, and the batch map against memcpy
bench_targets += executable('bench_map', 'bench_map.c',
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep],
  build_by_default : false)

# ns per call of the conic toolkit (conic*.c), against LAPACKE and the
# textbook formulas
bench_targets += executable('bench_conic', 'bench_conic.c',
  include_directories : inc,
  dependencies : [p2geom_dep, lapacke_dep, m_dep],
  build_by_default : false)

# the estimators: the 4-point solve, the DLT from 1e3 to 1e6 points, growth
# and peak memory; the small DLT against an older build (dlopen)
bench_targets += executable('bench_estimate', 'bench_estimate.c',
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep, cc.find_library('dl', required : false)],
  build_by_default : false)

# refinement: every cost at n = 10^3..10^5
bench_targets += executable('bench_refine', 'bench_refine.c',
  include_directories : inc,
  dependencies : [p2geom_dep, m_dep],
  build_by_default : false)

# the comparisons with OpenCV, when it is found (single thread)
opencv_dep = dependency('opencv4', required : get_option('opencv_bench'))
if opencv_dep.found() and add_languages('cpp', required : get_option('opencv_bench'), native : false)
  foreach b : ['bench_map_opencv', 'bench_conic_opencv', 'bench_estimate_opencv',
               'bench_refine_opencv',
               # robust homographies against findHomography's RANSAC and USAC
               'bench_robust_opencv', 'bench_warp_opencv',
               # the camera from a plane homography against calib3d
               'bench_camera_opencv']
    bench_targets += executable(b, b + '.cpp',
      include_directories : inc,
      dependencies : [p2geom_dep, opencv_dep, m_dep],
      override_options : ['cpp_std=c++11'],
      build_by_default : false)
  endforeach
endif
