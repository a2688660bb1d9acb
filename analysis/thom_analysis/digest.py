"""The content digest of a thom result file (io/FORMAT.md, "Digest"), as thom computes
it: SHA-256 over every dataset and every attribute but the root's `digest`, in name
order. Reading every dataset also makes HDF5 check each chunk's Fletcher-32 checksum, so
a file that --resume refuses as damaged or edited is refused here too."""

import hashlib

import h5py
import numpy as np

ATTRIBUTE = "digest"


def _tag(dtype):
    if dtype.kind not in "fiu" or dtype.itemsize not in (1, 2, 4, 8):
        raise ValueError(f"data of a kind thom never writes ({dtype})")
    return f"{dtype.kind}{dtype.itemsize}"


def _entry(tag, shape, data):
    return (tag.encode() + b"\0" + ",".join(str(d) for d in shape).encode() + b"\0"
            + hashlib.sha256(data).digest())


def _number(value):
    a = np.asarray(value)
    little = np.ascontiguousarray(a, dtype=a.dtype.newbyteorder("<"))
    return _entry(_tag(a.dtype), a.shape, little.tobytes())


def is_variable(obj, name):
    """True for a variable-length attribute (read without touching its value)."""
    return obj.attrs.get_id(name).dtype.kind == "O"


def attribute(obj, name):
    """obj.attrs[name]; a variable-length value is refused unread: its bytes would come
    from HDF5's global heap, which has no checksum (a damaged one crashes h5py)."""
    if is_variable(obj, name):
        raise ValueError(f"attribute '{name}' of '{obj.name}' is a variable-length string "
                         "(thom writes fixed-length strings)")
    return obj.attrs[name]


def write_string(obj, name, value):
    """A string attribute as thom writes it: fixed-length UTF-8 (for tests that craft files)."""
    data = value.encode("utf-8")
    obj.attrs.create(name, np.array(data, dtype=h5py.string_dtype("utf-8", len(data) + 1)))


def _attributes(obj, path, entries):
    for name in obj.attrs:
        if path == "/" and name == ATTRIBUTE:
            continue
        value = attribute(obj, name)
        if isinstance(value, (str, bytes, np.bytes_)):
            data = value.encode("utf-8") if isinstance(value, str) else bytes(value).split(b"\0")[0]
            entries[f"{path}@{name}"] = _entry("s", (), data)
        else:
            entries[f"{path}@{name}"] = _number(value)


def content_digest(f):
    """'sha256:<hex>' of an open h5py.File. Raises OSError/ValueError (h5py's) when a
    dataset cannot be read: a damaged chunk fails its checksum."""
    entries = {}
    _attributes(f, "/", entries)

    def visit(name, obj):
        path = "/" + name
        if isinstance(obj, h5py.Dataset):
            entries[path] = _number(obj[()])
        elif not isinstance(obj, h5py.Group):
            raise ValueError(f"{path} is an object of a kind thom never writes")
        _attributes(obj, path, entries)

    f.visititems(visit)
    h = hashlib.sha256()
    for key in sorted(entries, key=lambda k: k.encode()):
        h.update(key.encode() + b"\0" + entries[key])
    return "sha256:" + h.hexdigest()


def stored_digest(f):
    value = attribute(f, ATTRIBUTE) if ATTRIBUTE in f.attrs else None
    if isinstance(value, bytes):
        value = value.decode("utf-8", "replace")
    return value


def seal(path):
    """Rewrites the digest of `path` after an edit (for tests that craft files)."""
    with h5py.File(path, "a") as f:
        if ATTRIBUTE in f.attrs:
            del f.attrs[ATTRIBUTE]
        write_string(f, ATTRIBUTE, content_digest(f))
