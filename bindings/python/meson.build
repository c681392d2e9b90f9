# The cffi module, built in-tree so that `meson test` runs the pytest suite
# against the library just built.
py_mod = import('python')
# the Python meson itself runs under (Debian's python3 for Debian's meson,
# whose numpy, cffi and pytest the README installs), not whichever python3
# comes first on PATH (a pyenv or conda one may have none of them)
py = py_mod.find_installation(required : get_option('python'),
  modules : ['cffi', 'numpy', 'pytest'])

# the headers too (python3-dev), for the extension module
py_ok = py.found()
if py_ok
  py_ok = py.dependency(required : get_option('python')).found()
endif
summary('Python suite (pytest)', py_ok ? 'yes' : 'NO: SKIPPED', section : 'Tests')

if not py_ok
  warning('''the Python suite is SKIPPED: python3 with cffi, numpy and pytest, or its
  headers, were not found (on Debian: apt-get install python3-dev python3-cffi python3-numpy
  python3-pytest). `meson test` will not test the binding; -Dpython=enabled
  makes this an error.''')
else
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
