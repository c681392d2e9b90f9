# The documentation site (docs/build_site.py): `ninja -C build docs` writes
# build/docs/html.  It needs mandoc, python3-markdown and the in-tree Python
# module; -Ddocs=enabled makes a missing one an error.

# the guide's C program, built with the library like any consumer
guide_rectify = executable('guide_rectify', 'guide/rectify.c', dependencies : p2geom_dep)

docs_mandoc = find_program('mandoc', required : get_option('docs'))
docs_markdown = py_ok and run_command(py, '-c', 'import markdown', check : false).returncode() == 0
if get_option('docs').enabled() and not (py_ok and docs_markdown)
  error('-Ddocs=enabled needs the Python module (-Dpython) and python3-markdown')
endif
docs_ok = docs_mandoc.found() and py_ok and docs_markdown and not get_option('docs').disabled()
summary('Documentation site (ninja docs)', docs_ok ? 'yes' : 'NO', section : 'Tests')

if py_ok
  docs_env = {'PYTHONPATH' : meson.project_build_root() / 'bindings' / 'python' + ':'
                             + meson.project_source_root() / 'bindings' / 'python'}
  # the guide: the CLI, C and Python give the same frontal view of HZ example 2.12
  test('docs-guide', sh,
    args : [files('guide/rectify.sh'), p2geom_cli.full_path(), guide_rectify.full_path(),
            py.full_path(), meson.current_source_dir() / 'photo.png',
            meson.current_build_dir()],
    env : docs_env,
    depends : [p2geom_cli, guide_rectify, p2geom_ext],
    suite : 'docs')
  # the gallery's pictures show what their captions say
  test('docs-gallery', py,
    args : [meson.project_source_root() / 'tests' / 'check_docs_gallery.py',
            '--gallery', meson.current_source_dir() / 'gallery'],
    env : docs_env,
    depends : p2geom_ext,
    suite : 'docs',
    timeout : 120)
endif

if docs_ok
  docs_args = [files('build_site.py'), '--cli', p2geom_cli.full_path(),
               '--rectify-c', guide_rectify.full_path(), '--version', meson.project_version()]
  docs_site = custom_target('docs-site',
    output : 'html.stamp',
    command : [py, docs_args, '--out', meson.current_build_dir() / 'html', '--stamp', '@OUTPUT@'],
    env : docs_env,
    depends : [p2geom_cli, guide_rectify, p2geom_ext],
    build_always_stale : true,
    build_by_default : false)
  alias_target('docs', docs_site)   # ninja -C build docs
  # the same build into a scratch directory, so that meson test sees a
  # broken page or link
  test('docs-site', py,
    args : [docs_args, '--out', meson.current_build_dir() / 'html-test'],
    env : docs_env,
    depends : [p2geom_cli, guide_rectify, p2geom_ext],
    suite : 'docs',
    timeout : 300)
endif
