# SPDX-License-Identifier: MIT
"""Writes an upscaled (coarse-grained) copy of a case file: every sphere radius of its factories
times the scale factor s, nothing else changed.

The rules (Bierwisch, Kraft, Riedel, Moseler, J. Mech. Phys. Solids 57 (2009) 10-31, sec. 3;
docs/validation.md, "Particle upscaling"): lumps s times larger and s^3 fewer at the same mass
rate, the same density, moduli (Hertz-Mindlin with unchanged E is invariant), restitution,
sliding and rolling friction, Archard coefficient and inflow velocity. The time step is left to
the case's own rule (`time_step.rayleigh_fraction`, which scales with the radius), so a case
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


def scaled_case_text(template_text, scale, *, end_time=None, seed=None, name=None):
    """The template's text with every factory radius times `scale` (and the end time, the
    factories' seed and the case name replaced where given). The template must give the time
    step as `rayleigh_fraction` and its factories a plain `radius`; comments are kept."""
    if scale < 1:
        raise TemplateError("scale factor must be >= 1, got %r" % scale)
    case = yaml.safe_load(template_text)
    if "rayleigh_fraction" not in case.get("time_step", {}):
        raise TemplateError("time_step: the upscaled copies need rayleigh_fraction (dt ∝ r)")
    factories = case.get("factories", [])
    if not factories or any("radius" not in f for f in factories):
        raise TemplateError("factories: every factory needs a plain `radius`")
    if "particles" in case or "fills" in case:
        raise TemplateError("particles/fills: only factory streams are scaled")
    text = template_text
    for f in factories:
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
    for f, g in zip(factories, check["factories"]):
        assert abs(float(g["radius"]) - float(f["radius"]) * scale) < 1e-12
    return text
