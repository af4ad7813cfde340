"""catkin: the asm_test Python package (test/src/asm_test)."""
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=['asm_test'], package_dir={'': 'src'}))
