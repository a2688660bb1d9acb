"""Loading and validating a thom result file (io/FORMAT.md is the contract).

Everything that can go wrong with the input — missing file, not HDF5, damaged HDF5,
not a thom file, missing or malformed datasets — becomes one ThomFileError whose text
is a single line, so the command line tool can report it without a traceback.
"""

import configparser
import os
import stat
import subprocess
import sys
from types import SimpleNamespace

import h5py
import numpy as np

from . import digest

FORMAT = "thom-2"
PARAMETER_NAMES = ("d2", "d3", "d4", "r2", "r3", "beta2", "beta3")
DEFAULT_JOINT_BOX = ((-3.1415, 3.1415), (-3.1415, 3.1415))

# Datasets this tool reads: group -> name -> shape after the first (row) axis.
# A trailing 2 is the (lo, hi) axis of a box.
CASE_DATASETS = {
    "cusps": {"joint": (2, 2), "workspace": (2, 2), "cell": ()},
    "nodes": {"joint": (2, 2, 2), "workspace": (2, 2), "ball": (4, 2), "proof": (), "cell": ()},
    "internal_motion": {"joint": (2, 2), "line": (2,), "set_aside": (), "cell": ()},
    "indeterminate": {"cusp": (2, 2), "cusp_reason": (), "cusp_cell": (),
                      "node": (4, 2), "node_reason": (), "node_cell": (),
                      "pair": (4, 2), "pair_reason": (), "pair_cell": ()},
    "singular_set": {"joint": (2, 2), "workspace": (2, 2), "cell": ()},
}
SWEEP_DATASETS = {
    "sweep": {"params": None, "full_params": (7, 2), "cusps": (), "nodes": (),
              "internal_motion": (), "status": (), "seconds": (), "parent": (),
              "depth": ()},
}
# Root attributes the tables need; the others (version, boxes, ...) are shown if present.
REQUIRED_ATTRIBUTES = ("status", "ranks", "wall_seconds", "cusp_seconds", "node_seconds",
                       "cusps_proved", "nodes_proved", "cusp_precision", "node_precision",
                       "sweep")

# /sweep/status values.
PROVED, BOUNDARY, UNDECIDED, REFINED = 0, 1, 2, 3


class ThomFileError(Exception):
    """A result file that cannot be used; str() is 'PATH: reason' on one line."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")
        self.path = path
        self.reason = reason


class ThomResult:
    """A loaded result file. Groups are namespaces of numpy arrays, e.g. `cusps.joint`
    [N,2,2]; `attrs` holds the root attributes (strings decoded)."""

    def __init__(self, path, attrs, parameters, groups, sweep):
        self.path = path
        self.attrs = attrs
        self.parameters = parameters  # [7,2]
        self.cusps = groups["cusps"]
        self.nodes = groups["nodes"]
        self.internal_motion = groups["internal_motion"]
        self.indeterminate = groups["indeterminate"]
        self.singular_set = groups["singular_set"]
        self.sweep = sweep  # None for a single case
        # A single case's /cells/searched codes (cusps, nodes): 0 and 4 not searched.
        self.searched = None

    @property
    def name(self):
        return os.path.splitext(os.path.basename(self.path))[0]

    @property
    def is_sweep(self):
        return self.sweep is not None

    @property
    def config_text(self):
        return self.attrs.get("config", "")

    def parameter(self, name):
        """The (lo, hi) interval of one manipulator parameter."""
        return tuple(self.parameters[PARAMETER_NAMES.index(name)])

    def joint_box(self):
        """J from the config text ([search] theta2/theta3), or the format's default."""
        search = config_section(self.config_text, "search")
        box = []
        for key, default in zip(("theta2", "theta3"), DEFAULT_JOINT_BOX):
            box.append(_parse_interval(search.get(key)) or default)
        return tuple(box)

    def singular_set_precision(self):
        value = config_section(self.config_text, "search").get("singular_set_precision")
        try:
            return float(value) if value is not None else None
        except ValueError:
            return None


def load(path):
    """Reads and validates `path`; raises ThomFileError."""
    if not os.path.exists(path):
        raise ThomFileError(path, "no such file")
    if os.path.isdir(path):
        raise ThomFileError(path, "is a directory, not a result file")
    if not stat.S_ISREG(os.stat(path).st_mode):  # a FIFO would block
        raise ThomFileError(path, "not a regular file, not a result file")
    try:
        with open(path, "rb") as f:
            f.read(1)
    except OSError as e:
        raise ThomFileError(path, f"cannot read ({e.strerror or e})")
    try:
        is_hdf5 = h5py.is_hdf5(path)
    except Exception:  # h5py raises assorted errors on unreadable superblocks
        is_hdf5 = False
    if not is_hdf5:
        raise ThomFileError(path, "not an HDF5 file")
    if not _survives_reading(path):
        raise ThomFileError(path, "damaged HDF5 file (the HDF5 library crashed reading it)")
    return _load_hdf5(path)


def _load_hdf5(path):
    try:
        with h5py.File(path, "r") as f:
            return _read(path, f)
    except ThomFileError:
        raise
    except Exception as e:  # truncated or corrupted: HDF5 reports it in many ways
        raise ThomFileError(path, f"damaged HDF5 file ({_one_line(e)})")


# The HDF5 library under h5py may crash (a segmentation fault, a double free) on some
# damaged files instead of raising; thom's --resume, in C++, refuses them with a message.
# So the file is first read, exactly as below, in a child process.
_PROBE = (
    "import sys\n"
    "from thom_analysis import h5file\n"
    "try:\n"
    "    h5file._load_hdf5(sys.argv[1])\n"
    "except Exception:\n"
    "    pass  # an error h5py raises, or a ThomFileError: the reading itself reports it\n"
)


def _survives_reading(path):
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ, PYTHONPATH=package_root + os.pathsep + os.environ.get("PYTHONPATH", ""))
    probe = subprocess.run([sys.executable, "-c", _PROBE, path], env=env, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
    return probe.returncode >= 0  # negative: killed by a signal


def _read(path, f):
    try:
        if "format" in f.attrs and digest.is_variable(f, "format"):
            raise ThomFileError(path, f"not a thom result file of format '{FORMAT}' (its 'format' is a "
                                "variable-length string, as in files of format thom-1 and of other writers)")
        attrs = {k: _decode(digest.attribute(f, k)) for k in f.attrs}
    except ValueError as e:
        raise ThomFileError(path, f"damaged thom result file ({_one_line(e)})")
    fmt = attrs.get("format")
    if fmt is None:
        raise ThomFileError(path, f"not a thom result file (no 'format' attribute, expected '{FORMAT}')")
    if fmt != FORMAT:
        raise ThomFileError(path, f"unsupported format '{fmt}' (this tool reads '{FORMAT}')")
    for key in REQUIRED_ATTRIBUTES:
        if key not in attrs:
            raise ThomFileError(path, f"missing root attribute '{key}'")
    _check_digest(path, f)
    parameters = _dataset(path, f, "/parameters", (2,), rows=7)
    _check_boxes(path, "/parameters", parameters)
    groups = {g: _group(path, f, g, spec) for g, spec in CASE_DATASETS.items()}
    sweep = _read_sweep(path, f) if int(attrs["sweep"]) == 1 else None
    cells = len(sweep.status) if sweep is not None else 1
    _check_cells(path, groups, cells)
    result = ThomResult(path, attrs, parameters, groups, sweep)
    if sweep is None and "/cells/searched" in f:  # a single case: (cusps, nodes), io/FORMAT.md
        result.searched = tuple(int(v) for v in _dataset(path, f, "/cells/searched", (2,))[0])
    return result


def _check_digest(path, f):
    """The checks of thom's --resume: every dataset read (HDF5 verifies each chunk's
    checksum) and the content digest recomputed."""
    stored = digest.stored_digest(f)
    if stored is None:
        raise ThomFileError(path, "no content digest (written by a thom older than this tool, or not by thom)")
    try:
        actual = digest.content_digest(f)
    except Exception as e:  # a chunk failing its checksum, a foreign object
        raise ThomFileError(path, f"damaged thom result file ({_one_line(e)})")
    if actual != stored:
        raise ThomFileError(path, "modified after thom wrote it (its content digest does not match)")


def _read_sweep(path, f):
    sweep = _group(path, f, "sweep", SWEEP_DATASETS["sweep"])
    params = sweep.params
    if params.ndim != 3 or params.shape[2] != 2 or params.shape[1] < 1:
        raise ThomFileError(path, f"dataset /sweep/params has shape {params.shape}, expected (C, P, 2)")
    cells = params.shape[0]
    for name, value in vars(sweep).items():
        if len(value) != cells:
            raise ThomFileError(path, f"dataset /sweep/{name} has {len(value)} rows, /sweep/params has {cells}")
    names = _decode(f["/sweep/params"].attrs.get("names", ""))  # the digest refused variable-length strings
    sweep.names = [n.strip() for n in str(names).split(",") if n.strip()]
    if len(sweep.names) != params.shape[1]:
        raise ThomFileError(path, f"attribute names of /sweep/params ('{names}') does not name its {params.shape[1]} parameters")
    if not np.isin(sweep.status, (PROVED, BOUNDARY, UNDECIDED, REFINED)).all():
        raise ThomFileError(path, "dataset /sweep/status holds a value other than 0, 1, 2, 3")
    # /sweep/retried: leaves searched a second time ([sweep] retry_precision; absent before).
    sweep.retried = np.zeros(cells, dtype=np.int8)
    if "/sweep/retried" in f:
        sweep.retried = _dataset(path, f, "/sweep/retried", (), rows=cells)
    # /boundary: the certificate of each boundary leaf with witnesses ([sweep] witnesses).
    sweep.boundary = np.full(cells, -1, dtype=np.int8)
    if "boundary" in f:
        b_cell = _dataset(path, f, "/boundary/cell", ())
        b_verdict = _dataset(path, f, "/boundary/verdict", (), rows=len(b_cell))
        if len(b_cell) and (b_cell.min() < 0 or b_cell.max() >= cells):
            raise ThomFileError(path, "dataset /boundary/cell refers to no row of /sweep")
        sweep.boundary[b_cell] = b_verdict
    return sweep


def _group(path, f, group, spec):
    arrays = {}
    for name, shape in spec.items():
        full = f"/{group}/{name}"
        arrays[name] = _dataset(path, f, full, shape)
        if shape and shape[-1] == 2 and arrays[name].dtype.kind == "f":
            _check_boxes(path, full, arrays[name])
    return SimpleNamespace(**arrays)


def _dataset(path, f, name, shape, rows=None):
    obj = f.get(name)
    if obj is None:
        raise ThomFileError(path, f"missing dataset {name}")
    if not isinstance(obj, h5py.Dataset):
        raise ThomFileError(path, f"{name} is not a dataset")
    data = obj[()]
    if shape is not None:
        if data.ndim != 1 + len(shape) or tuple(data.shape[1:]) != tuple(shape) or \
                (rows is not None and data.shape[0] != rows):
            want = ", ".join(["N" if rows is None else str(rows)] + [str(s) for s in shape])
            raise ThomFileError(path, f"dataset {name} has shape {data.shape}, expected ({want})")
    if data.dtype.kind not in "fiu":
        raise ThomFileError(path, f"dataset {name} is not numeric ({data.dtype})")
    return data


def _check_boxes(path, name, boxes):
    if boxes.size and not np.isfinite(boxes).all():
        raise ThomFileError(path, f"dataset {name} holds a value that is not finite")
    if boxes.size and not (boxes[..., 0] <= boxes[..., 1]).all():
        raise ThomFileError(path, f"dataset {name} holds an interval with lo > hi")


def _check_cells(path, groups, cells):
    for g, name in (("cusps", "cell"), ("nodes", "cell"), ("internal_motion", "cell"),
                    ("indeterminate", "cusp_cell"), ("indeterminate", "node_cell"),
                    ("indeterminate", "pair_cell"),
                    ("singular_set", "cell")):
        index = getattr(groups[g], name)
        if index.size and (index.min() < 0 or index.max() >= cells):
            raise ThomFileError(path, f"dataset /{g}/{name} refers to a cell outside 0..{cells - 1}")
    # Columns of one group describe the same rows.
    for g, spec in CASE_DATASETS.items():
        for prefix in ("cusp", "node", "pair") if g == "indeterminate" else ("",):
            names = [n for n in spec if n.startswith(prefix)]
            lengths = {n: len(getattr(groups[g], n)) for n in names}
            if len(set(lengths.values())) > 1:
                raise ThomFileError(path, f"datasets of /{g} have different row counts {lengths}")


def _decode(value):
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.shape == ():
        return _decode(value[()])
    if isinstance(value, np.generic):
        return value.item()
    return value


def _one_line(error):
    text = " ".join(str(error).split())
    return text or type(error).__name__


def config_section(text, section):
    parser = configparser.ConfigParser(inline_comment_prefixes=("#", ";"),
                                       comment_prefixes=("#", ";"), strict=False,
                                       interpolation=None)
    try:
        parser.read_string(text or "")
    except configparser.Error:
        return {}
    return dict(parser[section]) if parser.has_section(section) else {}


def _parse_interval(text):
    if not text:
        return None
    text = text.strip()
    try:
        if text.startswith("[") and text.endswith("]"):
            lo, hi = (float(x) for x in text[1:-1].split(","))
            return (lo, hi)
        x = float(text)
        return (x, x)
    except ValueError:
        return None
