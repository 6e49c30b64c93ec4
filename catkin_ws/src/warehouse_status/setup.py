# Installs the warehouse_status Python module (bag analysis) for catkin_python_setup.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["warehouse_status"], package_dir={"": "src"}))
