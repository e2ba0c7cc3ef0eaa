"""The package's version: the libzerotwo release it is built with (and
bundles).  Read by setuptools for the wheel's metadata, too."""
__version__ = "1.1.0"
