"""Reads the column tables grit writes to HDF5 (sweep.h5, sequence.h5): one dataset per column,
each with its unit attribute, the column order in the root attribute "columns"."""
import h5py


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_columns(f):
    """From an open h5py file: {column: numpy array}, {column: unit}, root attributes."""
    names = [text(n) for n in f.attrs["columns"]]
    columns, units = {}, {}
    for name in names:
        d = f[name]
        columns[name] = d.asstr()[...] if h5py.check_string_dtype(d.dtype) else d[...]
        units[name] = text(d.attrs.get("unit", ""))
    return columns, units, {k: f.attrs[k] for k in f.attrs}
