# build/bindings/python/p2geom/_p2geom*.so: the in-tree extension module.
# p2geom/__init__.py extends the package path so that the sources under
# bindings/python and this module under the build tree form one package.
p2geom_cffi_c = custom_target('p2geom-cffi-source',
  input : [files('../gen_cffi.py'), meson.project_source_root() / 'include' / 'p2geom.h'],
  output : '_p2geom.c',
  command : [py, '@INPUT0@', '@INPUT1@', '@OUTPUT@'],
  depend_files : files('../p2geom_build.py', '_binding.c', '_binding.h'))

p2geom_ext = py.extension_module('_p2geom', p2geom_cffi_c,
  dependencies : [p2geom_dep, py.dependency()],
  c_args : ['-Wno-unused-parameter', '-Wno-pedantic', '-Wno-missing-field-initializers'],
  override_options : ['c_std=gnu99', 'warning_level=1'],
  install : false)
