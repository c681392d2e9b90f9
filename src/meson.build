p2geom_sources = files(
  'conic.c',
  'conic_classify.c',
  'conic_degenerate.c',
  'conic_fit.c',
  'conic_form.c',
  'conic_frame.c',
  'conic_tools.c',
  'conic_ellipse.c',
  'conic_circle.c',
  'cpu.c',
  'conic_distance.c',
  'lm.c',
  'cholesky.c',
  'jacobi.c',
  'conic_intersect.c',
  'decompose.c',
  'estimate_4pt.c',
  'estimate_affine.c',
  'estimate_batch.c',
  'estimate_dlt.c',
  'orient.c',
  'estimate_lines.c',
  'estimate_ml.c',
  'estimate_p1.c',
  'hierarchy.c',
  'incidence.c',
  'invariant.c',
  'kernel3.c',
  'map.c',
  'map_batch.c',
  'mat3.c',
  'normalize.c',
  'p1.c',
  'qr.c',
  'refine.c',
  'refine_cost.c',
  'refine_lm.c',
  'residual.c',
  # robust estimation: the driver, its models, sampler and scorer
  'robust.c',
  'robust_models.c',
  'robust_sample.c',
  'robust_score.c',
  'robust_sprt.c',
  'status.c',
  'status_rules.c',
  'svd.c',
  'svd_tri.c',
  # the camera from a plane homography
  'camera_calibrate.c',
  'camera_motion.c',
  'camera_pose.c',
  # images: warping and rectification
  'rectify.c',
  'rectify_lines.c',
  'segments.c',
  'segments_nfa.c',
  'segments_region.c',
  # vanishing points and automatic rectification
  'vanishing.c',
  'vanishing_search.c',
  'rectify_auto.c',
  'rectify_camera.c',
  'warp.c',
  'warp_bounds.c',
  'warp_coords.c',
  'warp_sample.c',
)

# The arguments of every object of the library.  No errno from libm: the
# library never reads it (no global state), and without it the compiler
# vectorises the square roots of the hot loops.  No contraction of a * b + c
# into a fused multiply-add (GCC's default in C99 mode, not clang's), so
# that every level of the dispatch gives the same bits.
p2geom_c_args = ['-DP2GEOM_BUILDING'] + cc.get_supported_arguments(
  '-fno-math-errno', '-ffp-contract=off')

# The levels of the dispatch (src/cpu.h): one static library per
# instruction set, its files compiled with that set's flags and reached only
# through a kernel table; src/README.md says how a file is added.  A level
# whose flags the compiler lacks is not built (its tables are NULL).
# each level's flags and files: levels.def, which the Python build reads too
p2geom_levels = {}
foreach line : import('fs').read('levels.def').split('\n')
  words = []
  foreach w : line.strip().split(' ')
    if w != ''
      words += w
    endif
  endforeach
  if words.length() > 2 and not line.startswith('#')
    level = p2geom_levels.get(words[0], {'flags' : [], 'files' : []})
    rest = []
    foreach w : words
      if rest.length() > 0 or (w != words[0] and w != words[1])
        rest += w
      endif
    endforeach
    level += {words[1] : level[words[1]] + rest}
    p2geom_levels += {words[0] : level}
  endif
endforeach
p2geom_level_libs = []
p2geom_level_args = []
if host_machine.cpu_family() in ['x86', 'x86_64']
  foreach name, level : p2geom_levels
    if cc.has_multi_arguments(level['flags'])
      p2geom_level_libs += static_library('p2geom_' + name, files(level['files']),
        include_directories : inc,
        c_args : p2geom_c_args + level['flags'],
        gnu_symbol_visibility : 'hidden',
        pic : true,
        install : false)
      p2geom_level_args += '-DP2_BUILD_' + name.to_upper()
    endif
  endforeach
endif

map_file = files('libp2geom.map')
map_path = meson.current_source_dir() / 'libp2geom.map'

p2geom_lib = both_libraries('p2geom',
  p2geom_sources,
  include_directories : inc,
  c_args : p2geom_c_args + p2geom_level_args,
  link_whole : p2geom_level_libs,
  gnu_symbol_visibility : 'hidden',
  dependencies : [lapacke_dep, m_dep, dependency('threads')],
  link_args : ['-Wl,--version-script=' + map_path],
  link_depends : map_file,
  version : meson.project_version(),
  soversion : soversion,
  install : true)

p2geom_dep = declare_dependency(
  link_with : p2geom_lib.get_shared_lib(),
  include_directories : inc)

# the static archive, for tests that must see hidden helpers
p2geom_static_dep = declare_dependency(
  link_with : p2geom_lib.get_static_lib(),
  include_directories : inc,
  dependencies : [lapacke_dep, m_dep])
