# SPDX-License-Identifier: MIT
"""What the CLI test modules share: where the program and the repository are, running it,
stopping it, reading its VTK outputs back, and comparing a resumed run with an uninterrupted
one. No tests here."""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET

import vtk

BIN = os.environ["CHUTEWEAR_BIN"]
ROOT = os.environ["CHUTEWEAR_ROOT"]
HERE = os.path.dirname(os.path.abspath(__file__))
TINY = os.path.join(HERE, "cases", "tiny.yaml")


def run(*args, timeout=120):
    return subprocess.run([BIN, *args], capture_output=True, text=True, timeout=timeout)


def assert_same_outputs(test, whole, parts, files, summary_keys):
    """A resumed run (`parts`) wrote `files` byte for byte as the uninterrupted one (`whole`),
    and the same summary values under `summary_keys`; it did resume. Returns both summaries."""
    for name in files:
        with open(os.path.join(whole, name), "rb") as a, \
                open(os.path.join(parts, name), "rb") as b:
            test.assertEqual(a.read(), b.read(), name + " differs after resume")
    with open(os.path.join(whole, "summary.json")) as a, \
            open(os.path.join(parts, "summary.json")) as b:
        sa, sb = json.load(a), json.load(b)
    for key in summary_keys:
        test.assertEqual(sa[key], sb[key], key)
    test.assertGreater(sb["resumed_from_step"], 0)
    return sa, sb


def kill_when(args, ready, linger, timeout=600):
    """Starts the program with `args`, waits until ready() (polled every 20 ms), lets it run
    `linger` s more and kills it with SIGKILL. Returns whether it was still running then."""
    p = subprocess.Popen([BIN, *args], stderr=subprocess.PIPE, text=True)
    deadline = time.time() + timeout
    while time.time() < deadline and p.poll() is None and not ready():
        time.sleep(0.02)
    time.sleep(linger)
    alive = p.poll() is None
    p.send_signal(signal.SIGKILL)
    p.communicate(timeout=30)
    return alive


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise AssertionError("VTK could not read " + path)
    return reader.GetOutput()


def pvd_files(path):
    root = ET.parse(path).getroot()
    return [(float(d.get("timestep")), os.path.join(os.path.dirname(path), d.get("file")))
            for d in root.iter("DataSet")]


def interrupt(test, p, out):
    """Ctrl-C to the running `p`: exit 130 and an "interrupted" summary in `out`. Returns its
    stderr."""
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    test.assertEqual(p.returncode, 130, err)
    with open(os.path.join(out, "summary.json")) as f:
        test.assertEqual(json.load(f)["status"], "interrupted")
    return err


def check_resume(test, case, stop_after, compare, edit=lambda text: text, extra_files=()):
    """Runs `case` (edited by `edit`, with `extra_files` beside it) once uninterrupted and once
    stopped by SIGINT as soon as the file `stop_after` exists, then resumed with --resume; the
    files `compare` of both output folders must be byte-identical. Returns the stop's stderr."""
    with tempfile.TemporaryDirectory() as d:
        for name in extra_files:
            shutil.copy(os.path.join(os.path.dirname(case), name), d)
        path = os.path.join(d, os.path.basename(case))
        with open(case) as f:
            text = edit(f.read())
        with open(path, "w") as f:
            f.write(text)
        whole, parts = os.path.join(d, "whole"), os.path.join(d, "parts")
        r = run("run", path, "--out", whole, "--quiet")
        test.assertEqual(r.returncode, 0, r.stderr)
        p = subprocess.Popen([BIN, "run", path, "--out", parts], stderr=subprocess.PIPE,
                             text=True)
        deadline = time.time() + 60
        while not os.path.exists(os.path.join(parts, stop_after)):
            test.assertIsNone(p.poll(), "the run ended before writing " + stop_after)
            test.assertLess(time.time(), deadline, "no " + stop_after + " after 60 s")
            time.sleep(0.01)
        err = interrupt(test, p, parts)
        r = run("run", path, "--out", parts, "--quiet", "--resume")
        test.assertEqual(r.returncode, 0, r.stderr)
        for name in compare:
            with open(os.path.join(whole, name), "rb") as a, \
                    open(os.path.join(parts, name), "rb") as b:
                test.assertEqual(a.read(), b.read(), name + " differs after resume")
        return err
