"""Interop: polygons from shapely and numpy, grasps back as shapely geometries.

Both sources hold floats, and floats reach the exact core only through a conversion the
caller names (the package's number policy, :mod:`exactcap.arithmetic.rationals`):

* ``conversion="binary"`` takes each double's exact value (``0.1`` becomes
  ``3602879701896397/36028797018963968``): the polygon is exactly the one the float program
  sees;
* ``conversion="shortest"`` takes the shortest decimal that rounds to the same value
  (``0.1`` becomes ``1/10``): the polygon someone typed, for data that went through text.
  For numpy ``float32`` arrays "shortest" is shortest at single precision.

Integer numpy arrays are exact and need no conversion; object arrays must hold exact
numbers (int, Fraction, decimal strings), never floats. A shapely polygon's holes are
refused: exactcap grasps simple polygons.

The way back (:func:`grasp_geometries`, :func:`polygon_to_shapely`) is float, because
shapely's coordinates are doubles: every exact value is correctly rounded. Cost: O(n).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any, Literal

from exactcap.arithmetic.radicals import nearest_float
from exactcap.arithmetic.rationals import parse_rational_text, to_rational
from exactcap.errors import NumberError, PolygonError
from exactcap.geometry.polygon import Point, Polygon
from exactcap.grasps.model import Grasp
from exactcap.plotting.grasps import GraspDrawing

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "Conversion",
    "GraspGeometries",
    "grasp_geometries",
    "polygon_from_numpy",
    "polygon_from_shapely",
    "polygon_to_shapely",
]

Conversion = Literal["binary", "shortest"]
_CONVERSIONS = ("binary", "shortest")


def _check_conversion(conversion: object) -> None:
    if conversion not in _CONVERSIONS:
        raise ValueError(
            f"conversion must be 'binary' (each double's exact value) or 'shortest' (the "
            f"shortest decimal that rounds to it), not {conversion!r}"
        )


def polygon_from_shapely(
    geometry: Any,
    *,
    conversion: Conversion,
    name: str | None = None,
    merge_collinear: bool = False,
) -> Polygon:
    """The exact polygon of a shapely ``Polygon``'s exterior ring.

    ``conversion`` is required: how each double becomes a rational (module docstring).
    The ring's closing point (equal to its first) is dropped; its orientation is kept.
    Raises :class:`PolygonError` for holes, for another geometry type, for an empty
    polygon and for 3-D coordinates, and for whatever :class:`Polygon` refuses.
    """
    _check_conversion(conversion)
    kind = getattr(geometry, "geom_type", None)
    if kind != "Polygon":
        raise PolygonError(
            f"expected a shapely Polygon, got {kind or type(geometry).__name__}"
            + (
                " (take one of its polygons: exactcap grasps one simple polygon)"
                if kind == "MultiPolygon"
                else ""
            )
        )
    if geometry.is_empty:
        raise PolygonError("the shapely polygon is empty")
    holes = len(geometry.interiors)
    if holes:
        raise PolygonError(
            f"the shapely polygon has {holes} hole{'s' if holes != 1 else ''} (interior "
            "rings); exactcap grasps simple polygons without holes: pass Polygon(p.exterior) "
            "to grasp the outline"
        )
    if geometry.has_z:
        raise PolygonError("the shapely polygon has z coordinates; exactcap is planar")
    coordinates = list(geometry.exterior.coords)
    if len(coordinates) > 1 and coordinates[0] == coordinates[-1]:
        coordinates.pop()
    return Polygon.from_floats(
        coordinates, mode=conversion, name=name, merge_collinear=merge_collinear
    )


def _from_numpy_float(value: Any, conversion: Conversion) -> Fraction:
    import numpy as np

    if not np.isfinite(value):
        raise NumberError(f"{float(value)!r} is not a finite number")
    if conversion == "binary":
        numerator, denominator = value.as_integer_ratio()  # exact for every float dtype
        return Fraction(numerator, denominator)
    return parse_rational_text(np.format_float_positional(value, unique=True, trim="0"))


def polygon_from_numpy(
    array: np.ndarray,
    *,
    conversion: Conversion | None = None,
    name: str | None = None,
    merge_collinear: bool = False,
) -> Polygon:
    """The exact polygon of an ``(n, 2)`` numpy array of vertices.

    Integer arrays are exact (``conversion`` is not needed). Float arrays need
    ``conversion`` (module docstring); it is an error to leave it out. Object arrays hold
    exact numbers, converted like JSON input (floats refused). Complex, boolean and other
    dtypes are refused. The array is not modified.
    """
    import numpy as np

    values = np.asarray(array)
    if values.ndim != 2 or values.shape[1] != 2:
        raise PolygonError(f"expected an array of shape (n, 2), got shape {values.shape}")
    kind = values.dtype.kind
    if kind == "f":
        if conversion is None:
            raise NumberError(
                f"a {values.dtype} array holds floats: say how to convert them exactly, "
                "conversion='binary' (each value's exact binary value) or 'shortest' (the "
                "shortest decimal that rounds to it)"
            )
        _check_conversion(conversion)
    elif kind not in "iuO":
        raise NumberError(
            f"arrays of dtype {values.dtype} are not supported (integers, floats or objects)"
        )
    points: list[Point] = []
    for index, (x, y) in enumerate(values):
        try:
            if kind in "iu":
                point = (Fraction(int(x)), Fraction(int(y)))
            elif kind == "f":
                assert conversion is not None
                point = (_from_numpy_float(x, conversion), _from_numpy_float(y, conversion))
            else:
                point = (to_rational(x), to_rational(y))
        except NumberError as error:
            raise NumberError(f"vertex {index}: {error}") from None
        points.append(point)
    return Polygon(points, name=name, merge_collinear=merge_collinear)


def polygon_to_shapely(polygon: Polygon) -> Any:
    """The polygon as a shapely ``Polygon`` (the user's vertices, correctly rounded)."""
    from shapely.geometry import Polygon as ShapelyPolygon

    return ShapelyPolygon([(nearest_float(x), nearest_float(y)) for x, y in polygon.vertices])


@dataclass(frozen=True, slots=True)
class GraspGeometries:
    """A grasp as shapely geometries (doubles, correctly rounded from the exact grasp).

    ``fingers`` is a ``MultiPoint`` of the two finger points and ``axis`` the
    ``LineString`` between them (both ``None`` for a type-3 family); ``family`` the
    ``MultiLineString`` of the two segments a type-3 family's fingers sweep (else
    ``None``); ``largest_opening`` the ``LineString`` of length ``D*`` on the axis,
    centred on the fingers' midpoint, for grasps with a capturing interval (else ``None``).
    """

    fingers: Any
    axis: Any
    family: Any
    largest_opening: Any


def grasp_geometries(grasp: Grasp) -> GraspGeometries:
    """The shapely geometries of an exact grasp (see :class:`GraspGeometries`)."""
    from shapely.geometry import LineString, MultiLineString, MultiPoint

    drawing = GraspDrawing.of_grasp(grasp)
    if drawing.family is not None:
        return GraspGeometries(None, None, MultiLineString([list(s) for s in drawing.family]), None)
    assert drawing.fingers is not None
    opening = drawing.opening_segment()
    return GraspGeometries(
        MultiPoint(list(drawing.fingers)),
        LineString(list(drawing.fingers)),
        None,
        None if opening is None else LineString(list(opening)),
    )
