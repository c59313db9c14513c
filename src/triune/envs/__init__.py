"""Task environments: worlds for the agents of the thesis' experiments."""

from triune.envs.explorer import ExplorerWorld

__all__ = ["ExplorerWorld"]
