from setuptools import setup

setup(cffi_modules=["p2geom_build.py:ffibuilder"])
