"""Rig files: a drill string described in TOML, read into the paper's parameter dataclasses.

A rig file names the physical quantities of the paper's Tables I-II in SI units, as a drilling
engineer names them, plus the top-drive gains and the set points to analyse.  :func:`load_rig`
reads one with the standard library's :mod:`tomllib`, checks every field (unit and range in
the message, one line, :class:`~drilltutor.errors.ParameterError`) and returns a frozen
:class:`Rig` holding a :class:`~drilltutor.parameters.PhysicalParameters` and an
:class:`~drilltutor.operating.OperatingPoint`.  :func:`template` is a commented example;
the shipped rigs (``paper``, ``shallow``, ``deep``) load by name.

Sections and fields (``*``: required; ``|``: one of the two forms):

====================  =================================  ============  ====================
field                 meaning (the paper's symbol)       unit          range
====================  =================================  ============  ====================
rig.name *            short name                         --            text
string.length *       pipe length (L)                    m             (0, 15000]
string.polar_moment   polar moment of the pipe (J)       m^4           (0, 0.01]
| outer_diameter      pipe outer diameter                m             (0, 1]
  + inner_diameter    pipe inner diameter                m             [0, outer)
string.shear_modulus  shear modulus (G) *                Pa            [1e9, 1e12]
string.density *      steel density (rho)                kg/m^3        [500, 25000]
string.torsional_damping *  distributed damping (gamma_t)  1/s         [0, 100]
top.damping *         top angular-momentum damping (g)   N m s/rad     [0, 1e9]
bha.inertia *         bottom-hole inertia (I_B)          kg m^2        (0, 1e6]
bit.static_friction * mu_sb                              --            (0, 5]
bit.coulomb_friction *  mu_cb (< mu_sb)                  --            (0, 5]
bit.velocity_decrease_rate *  gamma_b                    s/rad         (0, 100]
bit.viscous_damping * c_b                                N m s/rad     [0, 1e6]
bit.static_torque     T_sb                               N m           (0, 1e7]
| weight_on_bit       normal force on the bit (W_ob)     N             (0, 1e8]
  + bit_radius        bit radius (R_b), T_sb = W_ob R_b  m             (0, 1]
controller.kp | kp_si  proportional gain (normalised | SI)  - | N m s/rad  [0, 10] | [0, 1e9]
controller.ki | ki_si  integral gain (normalised | SI)      - | N m/rad    (0, 7000] | (0, 1e12]
set_point.omega0 *    default reference speed (Omega0)   rad/s         (0, 100]
set_point.range *     [low, high] analysed by default    rad/s         0 < low < high <= 100
set_point.count       points of the default grid         --            1..50 (default 3)
====================  =================================  ============  ====================

Axial fields (``string.young_modulus``, ``string.cross_section``, ``string.axial_damping``,
``top.axial_damping``, ``bha.mass``, ``bha.weight_on_bit_coefficient``) are optional: the
torsional analysis does not use them; when absent the paper's Table II values fill the
dataclass and :attr:`Rig.assumptions` says so.  SI gains become normalised gains through the
normalisation of the paper's Table III (``kp = kp_si * u_scale``, ``u_scale = 1 / (G J)`` in
the paper's convention).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, fields
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from .errors import ParameterError, ParameterTypeError
from .operating import OperatingPoint
from .parameters import (
    CONVENTIONS,
    FrictionParameters,
    NormalizedParameters,
    PhysicalParameters,
    normalize,
)

__all__ = ["Rig", "load_rig", "parse_rig", "shipped_rigs", "template", "FIELDS"]


@dataclass(frozen=True)
class _Field:
    """One numeric field of a rig file: where it goes, its unit and its allowed range."""

    key: str  # "section.name"
    meaning: str
    unit: str
    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def describe(self) -> str:
        left, right = ("(" if self.lo_open else "["), (")" if self.hi_open else "]")
        unit = f" {self.unit}" if self.unit != "-" else ""
        return f"{self.meaning}, in {left}{self.lo:g}, {self.hi:g}{right}{unit}"

    def check(self, value: Any, where: str) -> float:
        unit = f" [{self.unit}]" if self.unit != "-" else ""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            got = f"the text {value!r}" if isinstance(value, str) else type(value).__name__
            raise ParameterTypeError(f"{where}{self.key}{unit} must be a number "
                                     f"({self.describe()}), got {got}")
        x = float(value)
        bad = (not math.isfinite(x) or (x <= self.lo if self.lo_open else x < self.lo)
               or (x >= self.hi if self.hi_open else x > self.hi))
        if bad:
            raise ParameterError(f"{where}{self.key} = {x:g}{unit} is outside the allowed "
                                 f"range: {self.describe()}")
        return x


def _f(key, meaning, unit, lo, hi, lo_open=False, hi_open=False) -> _Field:
    return _Field(key, meaning, unit, lo, hi, lo_open, hi_open)


#: Every numeric field of a rig file, by ``"section.name"``.
FIELDS: dict[str, _Field] = {f.key: f for f in (
    _f("string.length", "pipe length L", "m", 0, 15000, lo_open=True),
    _f("string.polar_moment", "polar moment of the pipe J", "m^4", 0, 0.01, lo_open=True),
    _f("string.outer_diameter", "pipe outer diameter", "m", 0, 1, lo_open=True),
    _f("string.inner_diameter", "pipe inner diameter", "m", 0, 1, hi_open=True),
    _f("string.shear_modulus", "shear modulus G", "Pa", 1e9, 1e12),
    _f("string.density", "steel density rho", "kg/m^3", 500, 25000),
    _f("string.torsional_damping", "distributed torsional damping gamma_t", "1/s", 0, 100),
    _f("string.young_modulus", "Young modulus E", "Pa", 1e9, 1e12),
    _f("string.cross_section", "pipe cross-section Gamma", "m^2", 0, 1, lo_open=True),
    _f("string.axial_damping", "distributed axial damping gamma_a", "1/s", 0, 100),
    _f("top.damping", "top angular-momentum damping g", "N m s/rad", 0, 1e9),
    _f("top.axial_damping", "top axial viscous friction h", "kg/s", 0, 1e9),
    _f("bha.inertia", "bottom-hole inertia I_B", "kg m^2", 0, 1e6, lo_open=True),
    _f("bha.mass", "bottom-hole mass M_B", "kg", 0, 1e7, lo_open=True),
    _f("bha.weight_on_bit_coefficient", "weight-on-bit coefficient delta", "1/m", 0, 1e3,
       lo_open=True),
    _f("bit.static_friction", "static friction coefficient mu_sb", "-", 0, 5, lo_open=True),
    _f("bit.coulomb_friction", "Coulomb friction coefficient mu_cb", "-", 0, 5, lo_open=True),
    _f("bit.velocity_decrease_rate", "velocity decrease rate gamma_b", "s/rad", 0, 100,
       lo_open=True),
    _f("bit.viscous_damping", "bit viscous damping c_b", "N m s/rad", 0, 1e6),
    _f("bit.static_torque", "friction torque scale T_sb", "N m", 0, 1e7, lo_open=True),
    _f("bit.weight_on_bit", "normal force on the bit W_ob", "N", 0, 1e8, lo_open=True),
    _f("bit.bit_radius", "bit radius R_b", "m", 0, 1, lo_open=True),
    _f("controller.kp", "normalised proportional gain kp", "-", 0, 10),
    _f("controller.ki", "normalised integral gain ki", "-", 0, 7000, lo_open=True),
    _f("controller.kp_si", "proportional gain", "N m s/rad", 0, 1e9),
    _f("controller.ki_si", "integral gain", "N m/rad", 0, 1e12, lo_open=True),
    _f("set_point.omega0", "reference speed Omega0", "rad/s", 0, 100, lo_open=True),
    _f("set_point.range", "ends of the set-point range", "rad/s", 0, 100, lo_open=True),
    _f("set_point.count", "number of set points", "-", 1, 50),
)}

_TEXT = {"rig.name", "rig.title", "rig.source", "rig.assumptions", "controller.convention"}
_SECTIONS = ("rig", "string", "top", "bha", "bit", "controller", "set_point")
_REQUIRED = ("string.length", "string.shear_modulus", "string.density",
             "string.torsional_damping", "top.damping", "bha.inertia", "bit.static_friction",
             "bit.coulomb_friction", "bit.velocity_decrease_rate", "bit.viscous_damping",
             "set_point.omega0", "set_point.range")
#: Axial fields and the PhysicalParameters field each fills (paper's Table II when absent).
_AXIAL = {"string.young_modulus": "E", "string.cross_section": "Gamma",
          "string.axial_damping": "gamma_a", "top.axial_damping": "h", "bha.mass": "M_B",
          "bha.weight_on_bit_coefficient": "delta"}


@dataclass(frozen=True)
class Rig:
    """A drill string read from a rig file.

    Parameters
    ----------
    name, title, source : str
        Short name, one-line description and the citation of its parameters.
    physical : PhysicalParameters
        The paper's Table II quantities with the friction law of Table I attached.
    point : OperatingPoint
        The default set point ``Omega0`` [rad/s] and the normalised PI gains.
    omega0_range : tuple of float
        ``(low, high)`` of the default set-point grid [rad/s].
    omega0_count : int
        Number of points of the default grid (linearly spaced).
    convention : str
        Normalisation of the paper's Table III (``"paper"`` or ``"consistent"``).
    assumptions : tuple of str
        What the file (or the loader) assumed where the source lacks a value, and the
        analysis' own assumptions checked on this rig.
    path : str or None
        The file it was read from.
    """

    name: str
    title: str
    source: str
    physical: PhysicalParameters
    point: OperatingPoint
    omega0_range: tuple[float, float]
    omega0_count: int = 3
    convention: str = "paper"
    assumptions: tuple[str, ...] = ()
    path: str | None = field(default=None, compare=False)

    @property
    def params(self) -> NormalizedParameters:
        """The normalised parameters (the paper's Table III) of this string."""
        return normalize(self.physical, convention=self.convention)

    @property
    def kp_si(self) -> float:
        """Proportional gain in SI units [N m s/rad]: ``kp / u_scale``."""
        return self.point.kp / self.params.u_scale

    @property
    def ki_si(self) -> float:
        """Integral gain in SI units [N m/rad]: ``ki / u_scale``."""
        return self.point.ki / self.params.u_scale

    def set_points(self) -> tuple[float, ...]:
        """The default set-point grid: ``omega0_count`` speeds spanning ``omega0_range``.

        Returns
        -------
        tuple of float
            Reference speeds [rad/s] (the range's midpoint when the count is 1).
        """
        lo, hi = self.omega0_range
        if self.omega0_count == 1:
            return (0.5 * (lo + hi),)
        return tuple(float(x) for x in np.linspace(lo, hi, self.omega0_count))

    def as_dict(self) -> dict[str, Any]:
        """JSON-friendly description (physical parameters flattened, friction included).

        Returns
        -------
        dict
            ``name``, ``title``, ``source``, ``physical``, ``friction``, ``point``,
            ``kp_si``, ``ki_si``, ``omega0_range``, ``omega0_count``, ``convention``,
            ``assumptions``.
        """
        phys = {f.name: getattr(self.physical, f.name) for f in fields(self.physical)
                if f.name != "friction"}
        fr = {f.name: getattr(self.physical.friction, f.name)
              for f in fields(self.physical.friction)}
        return {"name": self.name, "title": self.title, "source": self.source,
                "physical": phys, "friction": fr, "point": self.point.as_dict(),
                "kp_si": self.kp_si, "ki_si": self.ki_si,
                "omega0_range": list(self.omega0_range), "omega0_count": self.omega0_count,
                "convention": self.convention, "assumptions": list(self.assumptions)}


def _flatten(data: dict[str, Any], where: str) -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for section, body in data.items():
        if section not in _SECTIONS:
            raise ParameterError(f"{where}unknown section [{section}] (known: "
                                 f"{', '.join(_SECTIONS)})")
        if not isinstance(body, dict):
            raise ParameterTypeError(f"{where}{section} must be a [{section}] table")
        for key, value in body.items():
            name = f"{section}.{key}"
            if name not in FIELDS and name not in _TEXT:
                known = sorted(k for k in (*FIELDS, *_TEXT) if k.startswith(section + "."))
                raise ParameterError(f"{where}unknown field {name} (known in [{section}]: "
                                     f"{', '.join(k.split('.')[1] for k in known)})")
            flat[name] = value
    return flat


def _num(flat: dict[str, Any], key: str, where: str) -> float | None:
    if key not in flat:
        return None
    return FIELDS[key].check(flat[key], where)


def _need(flat: dict[str, Any], key: str, where: str) -> float:
    if key not in flat:
        raise ParameterError(f"{where}{key} is missing ({FIELDS[key].describe()})")
    return FIELDS[key].check(flat[key], where)


def _one_of(flat, single: str, pair: tuple[str, str], where: str, what: str) -> tuple:
    """``(value of single, None)`` or ``(None, (a, b))``: exactly one form must be given."""
    has_single, has_pair = single in flat, [k in flat for k in pair]
    if has_single and any(has_pair):
        raise ParameterError(f"{where}give either {single} or {pair[0]} with {pair[1]} "
                             f"({what}), not both")
    if has_single:
        return _need(flat, single, where), None
    if not all(has_pair):
        missing = pair[has_pair.index(False)] if any(has_pair) else single
        raise ParameterError(f"{where}{missing} is missing ({what}: give {single}, or "
                             f"{pair[0]} with {pair[1]})")
    return None, (_need(flat, pair[0], where), _need(flat, pair[1], where))


def _text(flat: dict[str, Any], key: str, where: str, default: str = "") -> str:
    value = flat.get(key, default)
    if not isinstance(value, str):
        raise ParameterTypeError(f"{where}{key} must be text, got {type(value).__name__}")
    return value


def _friction(flat: dict[str, Any], where: str) -> tuple[FrictionParameters, list[str]]:
    mu_sb = _need(flat, "bit.static_friction", where)
    mu_cb = _need(flat, "bit.coulomb_friction", where)
    gamma_b = _need(flat, "bit.velocity_decrease_rate", where)
    c_b = _need(flat, "bit.viscous_damping", where)
    if not mu_sb > mu_cb:
        raise ParameterError(
            f"{where}bit.static_friction (mu_sb = {mu_sb:g}) must be > bit.coulomb_friction "
            f"(mu_cb = {mu_cb:g}): the analysis assumes the friction law of the paper's "
            f"Eq. (2) decreasing from mu_sb to mu_cb")
    t_sb, pair = _one_of(flat, "bit.static_torque", ("bit.weight_on_bit", "bit.bit_radius"),
                         where, "the friction torque scale T_sb [N m]")
    notes = []
    if pair is not None:
        t_sb = pair[0] * pair[1]
        notes.append(f"T_sb = W_ob R_b = {pair[0]:g} N x {pair[1]:g} m = {t_sb:g} N m")
    notes.append(f"friction law decreasing from mu_sb = {mu_sb:g} to mu_cb = {mu_cb:g} "
                 f"(gamma_b = {gamma_b:g} s/rad): the assumption of the analysis holds")
    return FrictionParameters(c_b=c_b, T_sb=t_sb, mu_cb=mu_cb, mu_sb=mu_sb,
                              gamma_b=gamma_b), notes


def _string(flat: dict[str, Any], where: str) -> tuple[dict[str, float], list[str]]:
    out = {"L": _need(flat, "string.length", where),
           "G": _need(flat, "string.shear_modulus", where),
           "rho": _need(flat, "string.density", where),
           "gamma_t": _need(flat, "string.torsional_damping", where),
           "g": _need(flat, "top.damping", where), "I_B": _need(flat, "bha.inertia", where)}
    J, pair = _one_of(flat, "string.polar_moment",
                      ("string.outer_diameter", "string.inner_diameter"), where,
                      "the pipe's polar moment J [m^4]")
    notes = []
    if pair is not None:
        od, id_ = pair
        if not id_ < od:
            raise ParameterError(f"{where}string.inner_diameter = {id_:g} m must be < "
                                 f"string.outer_diameter = {od:g} m")
        J = math.pi * (od ** 4 - id_ ** 4) / 32.0
        notes.append(f"J = pi (OD^4 - ID^4) / 32 = {J:.4g} m^4 from the diameters")
        if "string.cross_section" not in flat:
            out["Gamma"] = math.pi * (od ** 2 - id_ ** 2) / 4.0
    out["J"] = J
    missing = []
    for key, attr in _AXIAL.items():
        value = _num(flat, key, where)
        if value is not None:
            out[attr] = value
        elif attr not in out:
            missing.append(key)
    if missing:
        notes.append("axial fields not given (" + ", ".join(missing) + "): the torsional "
                     "analysis does not use them; the paper's Table II values fill them")
    return out, notes


def _controller(flat: dict[str, Any], where: str, p: PhysicalParameters,
                convention: str) -> tuple[float, float]:
    scale = normalize(p, convention=convention).u_scale
    gains = []
    for name in ("kp", "ki"):
        norm, si = f"controller.{name}", f"controller.{name}_si"
        if norm in flat and si in flat:
            raise ParameterError(f"{where}give either {norm} or {si}, not both")
        if si in flat:
            gains.append(_need(flat, si, where) * scale)
            FIELDS[norm].check(gains[-1], f"{where}(from {si}) ")
        elif norm in flat:
            gains.append(_need(flat, norm, where))
        else:
            raise ParameterError(f"{where}{norm} is missing ({FIELDS[norm].describe()}; "
                                 f"or give {si} in {FIELDS[si].unit})")
    return gains[0], gains[1]


def _set_points(flat: dict[str, Any], where: str) -> tuple[float, tuple[float, float], int]:
    omega0 = _need(flat, "set_point.omega0", where)
    rng = flat.get("set_point.range")
    spec = FIELDS["set_point.range"]
    if not isinstance(rng, list) or len(rng) != 2:
        raise ParameterError(f"{where}set_point.range must be [low, high] in rad/s "
                             f"(0 < low < high <= 100), got {rng!r}")
    lo, hi = (spec.check(v, where) for v in rng)
    if not lo < hi:
        raise ParameterError(f"{where}set_point.range = [{lo:g}, {hi:g}] rad/s needs "
                             f"low < high")
    count = flat.get("set_point.count", 3)
    if isinstance(count, bool) or not isinstance(count, int):
        raise ParameterTypeError(f"{where}set_point.count must be a whole number in [1, 50], "
                                 f"got {count!r}")
    FIELDS["set_point.count"].check(count, where)
    return omega0, (lo, hi), int(count)


def parse_rig(data: dict[str, Any], *, where: str = "", path: str | None = None) -> Rig:
    """Build a :class:`Rig` from the tables of a rig file (already parsed TOML).

    Parameters
    ----------
    data : dict
        The parsed TOML document (``tomllib.loads``).
    where : str
        Prefix of every error message (the file name and ``": "``).
    path : str or None
        Recorded as :attr:`Rig.path`.

    Returns
    -------
    Rig
    """
    if not isinstance(data, dict):
        raise ParameterTypeError(f"{where}a rig file is a TOML document of tables")
    flat = _flatten(data, where)
    name = _text(flat, "rig.name", where)
    if not name.strip():
        raise ParameterError(f"{where}rig.name is missing (a short name for the string)")
    convention = _text(flat, "controller.convention", where, "paper")
    if convention not in CONVENTIONS:
        raise ParameterError(f"{where}controller.convention must be one of "
                             f"{', '.join(CONVENTIONS)}, got {convention!r}")
    for key in _REQUIRED:
        if key not in flat:
            raise ParameterError(f"{where}{key} is missing ({FIELDS[key].describe()})")
    friction, notes_f = _friction(flat, where)
    values, notes_s = _string(flat, where)
    physical = PhysicalParameters(**values, friction=friction)
    kp, ki = _controller(flat, where, physical, convention)
    omega0, rng, count = _set_points(flat, where)
    stated = flat.get("rig.assumptions", [])
    if not isinstance(stated, list) or not all(isinstance(s, str) for s in stated):
        raise ParameterTypeError(f"{where}rig.assumptions must be a list of text lines")
    return Rig(name=name, title=_text(flat, "rig.title", where),
               source=_text(flat, "rig.source", where), physical=physical,
               point=OperatingPoint(omega0=omega0, kp=kp, ki=ki), omega0_range=rng,
               omega0_count=count, convention=convention,
               assumptions=tuple(stated) + tuple(notes_s) + tuple(notes_f), path=path)


def _shipped_dir():
    return resources.files("drilltutor") / "rigs"


def shipped_rigs() -> tuple[str, ...]:
    """Names of the rigs shipped with the package (``load_rig(name)`` loads each).

    Returns
    -------
    tuple of str
        Sorted names (``"paper"`` among them).
    """
    return tuple(sorted(p.name[:-5] for p in _shipped_dir().iterdir()
                        if p.name.endswith(".toml")))


def load_rig(rig: str | Path) -> Rig:
    """Read and check a rig file, or a shipped rig by name.

    Parameters
    ----------
    rig : str or Path
        A path to a ``.toml`` file, or the name of a shipped rig (:func:`shipped_rigs`).

    Returns
    -------
    Rig

    Raises
    ------
    ParameterError
        One line naming the file, the field, its unit and its range.
    """
    if isinstance(rig, Rig):
        return rig
    if not isinstance(rig, (str, Path)):
        raise ParameterTypeError(f"rig must be a file path or a shipped rig's name, got "
                                 f"{type(rig).__name__}")
    text_name = str(rig)
    if isinstance(rig, str) and not text_name.endswith(".toml") and "/" not in text_name:
        names = shipped_rigs()
        if text_name not in names:
            raise ParameterError(f"rig {text_name!r} is neither a .toml file nor a shipped "
                                 f"rig ({', '.join(names)})")
        resource = _shipped_dir() / f"{text_name}.toml"
        text, path = resource.read_text(encoding="utf-8"), f"{text_name}.toml"
    else:
        file = Path(rig)
        if not file.is_file():
            raise ParameterError(f"rig file {text_name} does not exist")
        text, path = file.read_text(encoding="utf-8"), str(file)
    where = f"{Path(path).name}: "
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"{where}not valid TOML ({exc})") from None
    return parse_rig(data, where=where, path=path)


def template() -> str:
    """A commented rig file: the paper's string, every field with its unit and range.

    Returns
    -------
    str
        TOML text that :func:`load_rig` accepts (it is ``rigs/paper.toml``'s content with
        every optional form explained).
    """
    return (_shipped_dir() / "template.toml.txt").read_text(encoding="utf-8")
