"""dustyFoam's Python side: mesh generation, case sweeps and post-processing."""

__all__ = ["__version__"]
__version__ = "0.1.0"
