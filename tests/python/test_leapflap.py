# SPDX-License-Identifier: MIT
"""The Python package against the CLI (the same JSON text, the same CSV), its error
path (the library's message, the model still usable) and two threads at once."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import leapflap

SETS = {"spring.stiffness_Nm_per_radian": 2.0}


def run_cli(cli, src, args, tmp_path):
    p = subprocess.run([cli] + args, cwd=src, capture_output=True, text=True)
    return p


def paper(src):
    return os.path.join(src, "examples", "paper.ini")


def test_version():
    assert leapflap.version().count(".") == 2


def test_leap_json_text_equals_cli(cli, src, tmp_path):
    """The same bytes as `leapflap leap --json`: every number printed at round-trip
    precision, so the parsed doubles are bit-identical too."""
    for sets in ({}, SETS, {"leap.target_speed_m_s": 8.0}):
        args = ["leap", "--config", paper(src), "--json", "--no-figures", "--out", str(tmp_path)]
        for k, v in sets.items():
            args += ["--set", f"{k}={v!r}"]
        p = run_cli(cli, src, args, tmp_path)
        assert p.returncode == 0, p.stderr
        m = leapflap.Model(paper(src), set=sets)
        r = m.leap(series=False)
        assert r == json.loads(p.stdout)
        assert m.leap_json() + "\n" == p.stdout
        assert r["lifted_off"] is True and r["liftoff_speed_m_s"] > 0.0


def test_leap_series_equals_csv(cli, src, tmp_path):
    p = run_cli(cli, src, ["leap", "--config", paper(src), "--set",
                           "spring.stiffness_Nm_per_radian=2.0", "--no-figures", "--out",
                           str(tmp_path)], tmp_path)
    assert p.returncode == 0, p.stderr
    with open(tmp_path / "leap.csv") as f:
        header = f.readline().strip().split(",")
    tab = np.loadtxt(tmp_path / "leap.csv", delimiter=",", skiprows=1)
    s = leapflap.Model(paper(src), set=SETS).leap()["series"]
    assert list(s) == header
    assert tab.shape[0] == len(s["t_s"]) > 100
    for c, name in enumerate(header):
        # the CSV prints %.10g: equal to 10 significant digits (half a unit in the 10th)
        np.testing.assert_allclose(s[name], tab[:, c], rtol=5.1e-10, atol=1e-300)


def test_config_same_as_cli_dump(cli, src, tmp_path):
    p = run_cli(cli, src, ["config", "dump", "--config", paper(src), "--set",
                           "spring.stiffness_Nm_per_radian=2.0"], tmp_path)
    assert p.returncode == 0, p.stderr
    m = leapflap.Model(paper(src), set=SETS)
    assert m.config_text() == p.stdout
    assert float(m.config()["spring.stiffness_Nm_per_radian"]) == 2.0
    assert m.get("spring.stiffness_Nm_per_radian") == 2.0


def test_bad_input_raises_library_message_and_model_stays_usable(src):
    with pytest.raises(leapflap.InputError) as e:
        leapflap.Model(os.path.join(src, "examples", "no-such-file.ini"))
    assert "no-such-file.ini" in str(e.value)
    m = leapflap.Model(paper(src), set=SETS)
    good = m.leap(series=False)
    with pytest.raises(ValueError) as e:
        m.set("spring.stiffness_Nm_per_radian", -1.0)
    assert "stiffness_Nm_per_radian = -1" in str(e.value) and "(0, 10000]" in str(e.value)
    assert isinstance(e.value, leapflap.Error) and e.value.status_name == "invalid input"
    with pytest.raises(leapflap.InputError, match="nonsense_key"):
        m.set("spring.nonsense_key", 1)
    with pytest.raises(leapflap.InputError):
        m.load_string("[spring]\nstiffness_Nm_per_radian = nan\n", "inline.ini")
    assert m.get("spring.stiffness_Nm_per_radian") == 2.0  # unchanged by the failures
    assert m.leap(series=False) == good


def test_two_threads_two_models_equal_serial(src):
    """cffi releases the GIL during each C call: the two leaps run at the same time, each
    on its own session, and give the serial results bit for bit."""
    models = [leapflap.Model(paper(src), set={"spring.stiffness_Nm_per_radian": k})
              for k in (1.5, 2.5)]
    serial = [m.leap() for m in models]
    out = [None, None]

    def work(i):
        out[i] = models[i].leap()

    ts = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    for a, b in zip(serial, out):
        sa, sb = a.pop("series"), b.pop("series")
        assert a == b
        for k in sa:
            assert np.array_equal(sa[k], sb[k])
    assert serial[0]["liftoff_speed_m_s"] != serial[1]["liftoff_speed_m_s"]


def test_copy_is_independent(src):
    m = leapflap.Model(paper(src), set=SETS)
    c = m.copy().set("spring.stiffness_Nm_per_radian", 3.0)
    assert m.get("spring.stiffness_Nm_per_radian") == 2.0
    assert c.get("spring.stiffness_Nm_per_radian") == 3.0


def test_sweep_equals_cli_csv(cli, src, tmp_path):
    vary = "spring.stiffness_Nm_per_radian=1.5,2,2.5"
    p = run_cli(cli, src, ["sweep", "--config", paper(src), "--stage", "leap", "--vary", vary,
                           "--out", str(tmp_path / "sw")], tmp_path)
    assert p.returncode == 0, p.stderr
    m = leapflap.Model(paper(src))
    r = leapflap.sweep(m, vary={"spring.stiffness_Nm_per_radian": [1.5, 2, 2.5]}, stage="leap",
                       threads=2)
    with open(tmp_path / "sw" / "sweep.csv") as f:
        assert r["csv"] == f.read()
    # each row is the single leap of that stiffness. Not bit for bit: the sweep's
    # evaluator runs lf_leap_run without recording samples, `leap` records them, and the
    # two differ in the last bit (measured: 1 ulp at k = 2), so within 4 ulp here.
    for k, speed in zip(r["spring.stiffness_Nm_per_radian"], r["liftoff_speed_m_s"]):
        one = leapflap.Model(paper(src), set={"spring.stiffness_Nm_per_radian": k})
        single = one.leap(series=False)["liftoff_speed_m_s"]
        assert abs(single - speed) <= 4 * np.spacing(speed)
    with pytest.raises(leapflap.InputError):
        leapflap.sweep(m, vary={"spring.stiffness_Nm_per_radian": [-1]}, stage="leap")
    with pytest.raises(leapflap.InputError):
        leapflap.sweep(m, vary={"spring.stiffness_Nm_per_radian": [1]}, stage="nonsense")


def test_unwrapped_stages_say_so(src):
    m = leapflap.Model(paper(src))
    with pytest.raises(NotImplementedError):
        m.fly()
