# SPDX-License-Identifier: MIT
"""leapflap: the leaping-ornithopter simulator (libleapflap) from Python.

    import leapflap
    m = leapflap.Model("examples/paper.ini", set={"spring.stiffness_Nm_per_radian": 2.0})
    r = m.leap()                     # the keys of `leapflap leap --json`
    r["liftoff_speed_m_s"], r["series"]["t_s"]   # NumPy arrays for the time series

Every call runs in libleapflap through cffi, which releases the GIL during the call:
models in different Python threads run in parallel. Errors raise leapflap.Error
(input errors leapflap.InputError, also a ValueError) with the library's message.
See docs/python.md.
"""
import csv
import io
import json

import numpy as np

from ._ffi import ffi, lib

__all__ = ["Error", "InputError", "Model", "sweep", "version"]

_INPUT = {1, 2, 4, 5, 8}  # statuses the caller's input causes (LF_STATUS_LIST, common.h)


class Error(Exception):
    """A libleapflap failure: .status (the lf_status number), .status_name, and the
    library's sentence as the message."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = int(status)
        self.status_name = ffi.string(lib.lf_status_name(status)).decode()


class InputError(Error, ValueError):
    """Invalid input (the CLI would exit 2): out of range, unknown key, unreadable file."""


def _raise(status, err):
    msg = ffi.string(err.msg).decode("utf-8", "replace")
    cls = InputError if int(status) in _INPUT else Error
    raise cls(status, msg)


def _check(status, err):
    if status != lib.LF_OK:
        _raise(status, err)


def _take_string(pp):
    """Copy the library's string *pp into Python and free it."""
    if pp[0] == ffi.NULL:
        return None
    try:
        return ffi.string(pp[0]).decode()
    finally:
        lib.lf_free(pp[0])


def version():
    """The library's version string."""
    return ffi.string(lib.lf_version()).decode()


def _format(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # round-trip text: the same double reaches the library
    return str(value)


class Model:
    """A vehicle and run definition: every stage's defaults, then an INI file, then
    overrides, validated as `leapflap --config FILE --set KEY=VALUE` validates them."""

    def __init__(self, config=None, set=None):
        err = ffi.new("lf_error *")
        out = ffi.new("lf_session **")
        path = None if config is None else str(config).encode()
        _check(lib.lf_session_create(path if path is not None else ffi.NULL, out, err), err)
        self._s = ffi.gc(out[0], lib.lf_session_free)
        for key, value in (set or {}).items():
            self.set(key, value)

    def set(self, key, value):
        """Set "section.key" to value (the CLI's --set). Raises InputError, leaving the
        model as it was, when the key is unknown or the value out of range."""
        err = ffi.new("lf_error *")
        text = f"{key}={_format(value)}".encode()
        _check(lib.lf_session_set(self._s, text, err), err)
        return self

    def get(self, key):
        """The numeric value of "section.key" (enums and booleans as numbers)."""
        err = ffi.new("lf_error *")
        v = ffi.new("double *")
        _check(lib.lf_session_get(self._s, key.encode(), v, err), err)
        return v[0]

    def load_string(self, text, name="<string>"):
        """Apply INI text over the current values."""
        err = ffi.new("lf_error *")
        _check(lib.lf_session_load_string(self._s, text.encode(), name.encode(), err), err)
        return self

    def config_text(self):
        """The effective configuration as `leapflap config dump` prints it."""
        err = ffi.new("lf_error *")
        pp = ffi.new("char **")
        _check(lib.lf_session_config_dump(self._s, pp, err), err)
        return _take_string(pp)

    def config(self):
        """The effective configuration: {"section.key": value text} of `config dump`."""
        out, section = {}, None
        for line in self.config_text().splitlines():
            line = line.strip()
            if not line or line[0] in ";#":
                continue
            if line.startswith("[") and line.endswith("]"):
                section = line[1:-1]
                continue
            if "=" in line and section:
                key, value = line.split("=", 1)
                value = value.split(" ;", 1)[0].split(" #", 1)[0].strip()
                out[f"{section}.{key.strip()}"] = value
        return out

    def copy(self):
        """An independent copy (values only)."""
        err = ffi.new("lf_error *")
        out = ffi.new("lf_session **")
        _check(lib.lf_session_clone(self._s, out, err), err)
        m = Model.__new__(Model)
        m._s = ffi.gc(out[0], lib.lf_session_free)
        return m

    def leap_json(self):
        """The text `leapflap leap --json` prints, without its final newline."""
        err = ffi.new("lf_error *")
        pj = ffi.new("char **")
        pn = ffi.new("size_t *")
        _check(lib.lf_session_leap(self._s, pj, ffi.NULL, pn, err), err)
        return _take_string(pj)

    def leap(self, series=True):
        """`leapflap leap --json` as a dict, plus "series": {column: NumPy array} (the
        columns of leap.csv) when series is true. A leap that does not lift off is a
        result with "lifted_off": False, not an exception."""
        err = ffi.new("lf_error *")
        pj = ffi.new("char **")
        ps = ffi.new("double **") if series else ffi.NULL
        pn = ffi.new("size_t *")
        _check(lib.lf_session_leap(self._s, pj, ps, pn, err), err)
        result = json.loads(_take_string(pj))
        if series:
            n, nc = pn[0], lib.lf_leap_series_ncols()
            try:
                tab = np.frombuffer(ffi.buffer(ps[0], n * nc * 8), dtype=np.float64)
                tab = tab.reshape(n, nc).copy()
            finally:
                lib.lf_free(ps[0])
            result["series"] = {
                ffi.string(lib.lf_leap_series_name(c)).decode(): tab[:, c] for c in range(nc)
            }
        return result

    def _not_yet(self, what):
        raise NotImplementedError(
            f"Model.{what}(): not wrapped yet; its JSON is still built in the CLI "
            f"(run `leapflap {what} --json`); see docs/python.md"
        )

    def linkage(self):
        self._not_yet("linkage")

    def aero(self):
        self._not_yet("aero")

    def fly(self):
        self._not_yet("fly")

    def trim(self):
        self._not_yet("trim")

    def run(self):
        self._not_yet("run")


def sweep(model, vary, stage="leap", threads=0):
    """Run a sweep of model: vary is {"section.key": "a:b:n" or [v1, v2, ...]}, stage
    "aero", "leap", "flight" or "full", threads OpenMP threads (0: the default).
    Returns the rows of `leapflap sweep`'s sweep.csv as {column: NumPy array} (text
    columns as lists of str; empty cells as NaN)."""
    specs = []
    for key, v in vary.items():
        if isinstance(v, str):
            specs.append(f"{key}={v}")
        else:
            specs.append(f"{key}=" + ",".join(_format(x) for x in v))
    keep = [ffi.new("char[]", s.encode()) for s in specs]
    arr = ffi.new("const char *[]", keep)
    err = ffi.new("lf_error *")
    pp = ffi.new("char **")
    _check(lib.lf_session_sweep(model._s, stage.encode(), arr, len(specs), int(threads), pp, err),
           err)
    text = _take_string(pp)
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    cols = {}
    for c, name in enumerate(header):
        vals = [r[c] for r in body]
        try:
            cols[name] = np.array([float(v) if v != "" else np.nan for v in vals])
        except ValueError:
            cols[name] = vals
    cols["csv"] = text
    return cols
