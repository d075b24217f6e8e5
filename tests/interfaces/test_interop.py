"""Interop: shapely and numpy in (with the conversion stated), shapely geometries out."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
import shapely
from shapely.geometry import MultiPolygon, Point
from shapely.geometry import Polygon as ShapelyPolygon

from exactcap import Polygon, analyse
from exactcap.arithmetic.radicals import nearest_float_sqrt
from exactcap.errors import NumberError, PolygonError
from exactcap.interop import (
    grasp_geometries,
    polygon_from_numpy,
    polygon_from_shapely,
    polygon_to_shapely,
)
from tests.helpers import NOTCHED_RECTANGLE

TENTHS = [(0.0, 0.0), (1.1, 0.0), (1.1, 0.7), (0.0, 0.7)]


def test_shapely_polygon_in_binary_and_shortest() -> None:
    shape = ShapelyPolygon(TENTHS)
    binary = polygon_from_shapely(shape, conversion="binary")
    shortest = polygon_from_shapely(shape, conversion="shortest")
    assert len(binary) == len(shortest) == 4  # the closing point is dropped
    assert binary.vertices[1][0] == Fraction(1.1) != Fraction(11, 10)
    assert shortest.vertices[1] == (Fraction(11, 10), Fraction(0))
    assert shortest.vertices[2] == (Fraction(11, 10), Fraction(7, 10))


def test_shapely_conversion_must_be_stated() -> None:
    with pytest.raises(TypeError):
        polygon_from_shapely(ShapelyPolygon(TENTHS))  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="'binary'"):
        polygon_from_shapely(ShapelyPolygon(TENTHS), conversion="round")  # type: ignore[arg-type]


def test_shapely_holes_and_other_geometries_are_refused() -> None:
    donut = ShapelyPolygon(
        [(0, 0), (10, 0), (10, 10), (0, 10)], [[(2, 2), (4, 2), (4, 4)], [(6, 6), (8, 6), (8, 8)]]
    )
    with pytest.raises(PolygonError, match=r"has 2 holes .*Polygon\(p.exterior\)"):
        polygon_from_shapely(donut, conversion="binary")
    outline = polygon_from_shapely(ShapelyPolygon(donut.exterior), conversion="binary")
    assert len(outline) == 4
    with pytest.raises(PolygonError, match="MultiPolygon"):
        polygon_from_shapely(MultiPolygon([ShapelyPolygon(TENTHS)]), conversion="binary")
    with pytest.raises(PolygonError, match="got Point"):
        polygon_from_shapely(Point(0, 0), conversion="binary")
    with pytest.raises(PolygonError, match="got list"):
        polygon_from_shapely(TENTHS, conversion="binary")
    with pytest.raises(PolygonError, match="empty"):
        polygon_from_shapely(ShapelyPolygon(), conversion="binary")
    with pytest.raises(PolygonError, match="z coordinates"):
        polygon_from_shapely(ShapelyPolygon([(0, 0, 1), (1, 0, 1), (0, 1, 1)]), conversion="binary")


def test_invalid_shapely_polygons_get_exactcap_messages() -> None:
    bow = ShapelyPolygon([(0, 0), (2, 2), (2, 0), (0, 2)])
    with pytest.raises(PolygonError, match="cross at"):
        polygon_from_shapely(bow, conversion="shortest")


def test_numpy_integer_arrays_are_exact_without_conversion() -> None:
    array = np.array(NOTCHED_RECTANGLE, dtype=np.int64)
    polygon = polygon_from_numpy(array)
    assert polygon.vertices == Polygon(NOTCHED_RECTANGLE).vertices
    big = np.array([[0, 0], [2**62, 0], [0, 2**62]], dtype=np.int64)
    assert polygon_from_numpy(big).vertices[1][0] == 2**62  # no float on the way


def test_numpy_float_arrays_need_a_stated_conversion() -> None:
    array = np.array(TENTHS)
    with pytest.raises(NumberError, match="conversion='binary'"):
        polygon_from_numpy(array)
    assert polygon_from_numpy(array, conversion="binary").vertices[1][0] == Fraction(1.1)
    assert polygon_from_numpy(array, conversion="shortest").vertices[1][0] == Fraction(11, 10)


def test_numpy_float32_shortest_is_shortest_at_single_precision() -> None:
    array = np.array(TENTHS, dtype=np.float32)
    binary = polygon_from_numpy(array, conversion="binary")
    assert binary.vertices[1][0] == Fraction(float(np.float32(1.1)))
    assert polygon_from_numpy(array, conversion="shortest").vertices[1][0] == Fraction(11, 10)


def test_numpy_object_arrays_hold_exact_numbers_only() -> None:
    exact = np.array(
        [["0", "0"], ["11/10", "0"], [Fraction(11, 10), "0.7"], [0, "7/10"]], dtype=object
    )
    assert polygon_from_numpy(exact).vertices[2] == (Fraction(11, 10), Fraction(7, 10))
    with pytest.raises(NumberError, match=r"vertex 1: 1\.1 is a float"):
        polygon_from_numpy(np.array([[0, 0], [1.1, 0], [1, 1]], dtype=object))


def test_numpy_bad_shapes_dtypes_and_values() -> None:
    with pytest.raises(PolygonError, match=r"shape \(n, 2\), got shape \(4, 3\)"):
        polygon_from_numpy(np.zeros((4, 3)), conversion="binary")
    with pytest.raises(NumberError, match="complex128"):
        polygon_from_numpy(np.zeros((4, 2), dtype=complex))
    with pytest.raises(NumberError, match="vertex 2: nan is not a finite number"):
        polygon_from_numpy(np.array([[0, 0], [1, 0], [np.nan, 1]]), conversion="binary")


def test_numpy_input_is_not_modified() -> None:
    array = np.array(TENTHS)
    before = array.copy()
    polygon_from_numpy(array, conversion="shortest")
    assert np.array_equal(array, before)


def test_round_trip_through_shapely_keeps_dyadic_vertices() -> None:
    polygon = Polygon(NOTCHED_RECTANGLE)
    again = polygon_from_shapely(polygon_to_shapely(polygon), conversion="binary")
    assert again.vertices == polygon.vertices


def test_grasp_geometries_match_the_exact_grasp() -> None:
    analysis = analyse(Polygon(NOTCHED_RECTANGLE), include_stretching="all")
    best = analysis.ranked[0]
    geometries = grasp_geometries(best)
    assert best.fingers is not None and best.interval is not None
    assert [(p.x, p.y) for p in geometries.fingers.geoms] == [(5.0, 1.0), (5.0, 5.0)]
    assert geometries.axis.length == pytest.approx(4.0)
    assert geometries.largest_opening.length == pytest.approx(
        nearest_float_sqrt(best.interval.hi_squared)
    )
    assert geometries.largest_opening.centroid.equals(Point(5, 3))
    assert geometries.family is None
    # both fingers lie on the polygon's boundary
    shape = polygon_to_shapely(analysis.polygon)
    assert all(shape.exterior.distance(p) == 0 for p in geometries.fingers.geoms)
    families = [g for g in analysis.grasps if g.family is not None]
    assert families
    family = grasp_geometries(families[0])
    assert family.fingers is None and family.largest_opening is None
    assert family.family.geom_type == "MultiLineString" and len(family.family.geoms) == 2
    assert all(shapely.within(s, shape.exterior.buffer(1e-12)) for s in family.family.geoms)
