p2geom_sources = files(
  'conic.c',
  'conic_classify.c',
  'conic_degenerate.c',
  'conic_eigen.c',
  'conic_fit.c',
  'conic_form.c',
  'conic_frame.c',
  'conic_tools.c',
  'conic_ellipse.c',
  'conic_circle.c',
  'conic_distance.c',
  'lm.c',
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
  'svd.c',
  'svd_tri.c',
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
  'warp_sample_avx2.c',
)

map_file = files('libp2geom.map')
map_path = meson.current_source_dir() / 'libp2geom.map'

p2geom_lib = both_libraries('p2geom',
  p2geom_sources,
  include_directories : inc,
  # no errno from libm: the library never reads it (no global state), and
  # without it the compiler vectorises the square roots of the hot loops
  c_args : ['-DP2GEOM_BUILDING'] + cc.get_supported_arguments('-fno-math-errno'),
  gnu_symbol_visibility : 'hidden',
  dependencies : [lapacke_dep, m_dep],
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
