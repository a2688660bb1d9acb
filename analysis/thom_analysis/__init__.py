"""Post-processing of thom result files (layout: io/FORMAT.md): the paper's Fig. 2,
Table-2-like tables and sweep classification maps."""

from .h5file import ThomFileError, ThomResult, load

__all__ = ["ThomFileError", "ThomResult", "load"]
