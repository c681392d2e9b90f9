# The cffi module, built in-tree so that `meson test` runs the pytest suite
# against the library just built.
py_mod = import('python')
py = py_mod.find_installation('python3', required : get_option('python'),
  modules : ['cffi', 'numpy', 'pytest'])

if py.found()
  subdir('p2geom')
  test('pytest', py,
    args : ['-m', 'pytest', '-q', '-p', 'no:cacheprovider',
            meson.current_source_dir() / 'tests'],
    env : {'PYTHONPATH' : meson.current_build_dir() + ':' + meson.current_source_dir(),
           'P2GEOM_BUILD_ROOT' : meson.project_build_root()},
    depends : p2geom_ext,
    workdir : meson.current_source_dir(),
    suite : 'python',
    timeout : 600)
endif
