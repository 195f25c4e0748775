# SPDX-License-Identifier: MIT
"""Writes an upscaled (coarse-grained) copy of a case file: every sphere radius of its factories,
or the `scale` of every clump template they insert, times the scale factor s, nothing else
changed.

The rules (Bierwisch, Kraft, Riedel, Moseler, J. Mech. Phys. Solids 57 (2009) 10-31, sec. 3;
docs/validation.md, "Particle upscaling"): lumps s times larger and s^3 fewer at the same mass
rate, the same density, moduli (Hertz-Mindlin with unchanged E is invariant), restitution,
sliding and rolling friction, Archard coefficient and inflow velocity. The time step is left to
the case's own rule (`time_step.rayleigh_fraction`, which scales with the smallest (sub-)sphere
radius), so a case
with a fixed `time_step.value` is refused. The end time and the factories' seed may be changed
too (a shortened run, another realisation).
"""
import re

import yaml


class TemplateError(ValueError):
    pass


def _replace_once(text, pattern, repl, what):
    new, n = re.subn(pattern, repl, text, count=0, flags=re.M)
    if n != 1:
        raise TemplateError("%s: expected exactly one '%s' line, found %d" % (what, pattern, n))
    return new


def _scaled_clump(text, clumps, name, scale):
    """The one-line template `- {name: NAME, ..., scale: X}` with its scale × `scale`."""
    entry = [c for c in clumps if c.get("name") == name]
    if len(entry) != 1 or "scale" not in entry[0]:
        raise TemplateError("clumps: the factories' template '%s' needs an explicit `scale`" % name)
    old = entry[0]["scale"]
    return _replace_once(text, r"^(\s*- \{name: %s\b.*\bscale:\s*)%s\b" % (re.escape(name),
                                                                           re.escape(str(old))),
                         r"\g<1>%.10g" % (float(old) * scale), "clumps.%s.scale" % name)


def scaled_case_text(template_text, scale, *, end_time=None, seed=None, name=None):
    """The template's text with every factory radius times `scale` (and the end time, the
    factories' seed and the case name replaced where given); a factory with `clump: NAME` gets
    its template's `scale` times `scale` instead (the template a one-line `- {name: NAME, ...,
    scale: X}`). The template must give the time step as `rayleigh_fraction` and its factories a
    plain `radius` or `clump`; comments are kept."""
    if scale < 1:
        raise TemplateError("scale factor must be >= 1, got %r" % scale)
    case = yaml.safe_load(template_text)
    if "rayleigh_fraction" not in case.get("time_step", {}):
        raise TemplateError("time_step: the upscaled copies need rayleigh_fraction (dt ∝ r)")
    factories = case.get("factories", [])
    if not factories or any(("radius" in f) == ("clump" in f) for f in factories):
        raise TemplateError("factories: every factory needs a plain `radius` or a `clump`")
    if "particles" in case or "fills" in case:
        raise TemplateError("particles/fills: only factory streams are scaled")
    text = template_text
    for f in factories:
        if "clump" in f:
            text = _scaled_clump(text, case.get("clumps", []), f["clump"], scale)
            continue
        r = float(f["radius"])
        text = _replace_once(text, r"^(\s*radius:\s*)%s\b" % re.escape(str(f["radius"])),
                             r"\g<1>%.10g" % (r * scale), "factories.radius")
    if end_time is not None:
        text = _replace_once(text, r"^end_time:.*$", "end_time: %.10g" % end_time, "end_time")
    if seed is not None:
        text, n = re.subn(r"^(\s*seed:\s*)\d+", r"\g<1>%d" % seed, text, flags=re.M)
        if n != len(factories):
            raise TemplateError("factories.seed: expected one per factory")
    if name is not None:
        text = _replace_once(text, r"^name:.*$", "name: " + name, "name")
    check = yaml.safe_load(text)
    scales = {c["name"]: float(c.get("scale", 1)) for c in case.get("clumps", [])}
    for f, g in zip(factories, check["factories"]):
        if "radius" in f:
            assert abs(float(g["radius"]) - float(f["radius"]) * scale) < 1e-12
        else:
            new = {c["name"]: float(c["scale"]) for c in check["clumps"]}[g["clump"]]
            assert abs(new - scales[f["clump"]] * scale) < 1e-12
    return text
