#!/usr/bin/env python3
"""Writes the committed seeds of the byte-layout harnesses (interval_kernel, certifier, c_api) into
fuzz/corpus/<name>/ (docs/fuzzing.md). Each seed follows the harness's decoding order, so that the
fuzzer starts from inputs that reach the interesting code: subnormal, signed-zero, infinite, NaN and
huge operands; routes through the middle of the region, at its corners and outside it; invalid
options; arbitrary knots; every C API operation. Re-run after changing a harness's layout:
    python3 fuzz/seed_sources/make_binary_seeds.py
"""
import math
import os
import struct
import sys

here = os.path.dirname(os.path.abspath(__file__))
corpus = os.path.join(here, "..", "corpus")


def u8(v):
    return struct.pack("<B", v & 0xFF)


def u16(v):
    return struct.pack("<H", v & 0xFFFF)


def f64(v):
    return struct.pack("<d", v)


def u64(v):
    return struct.pack("<Q", v & 0xFFFFFFFFFFFFFFFF)


# ---- interval_kernel: double = family byte + 8 payload bytes ---------------------------------
def raw(v):  # family 0: the raw bits of v
    return u8(0) + f64(v)


def special(i):  # family 1: index into the harness's special-value table
    return u8(1) + u64(i)


def interval(shape, *doubles):
    return u8(shape) + b"".join(doubles)


def write(name, seeds):
    d = os.path.join(corpus, name)
    os.makedirs(d, exist_ok=True)
    for old in os.listdir(d):
        os.remove(os.path.join(d, old))
    for seed_name, data in seeds.items():
        with open(os.path.join(d, seed_name), "wb") as f:
            f.write(data)


def segment_tail(p, a, b, degenerate, radius):
    return b"".join(raw(v) for v in p + a + b) + u8(degenerate) + raw(radius)


tiny = 5e-324
interval_seeds = {
    "ordinary": interval(3, raw(-1.5), raw(2.25)) + interval(3, raw(0.5), raw(3.0)) + raw(1.0)
    + u8(2) + u8(3) + segment_tail([1, 2, 3], [0, 0, 0], [4, 0, 0], 0, 0.5) + u8(0),
    "subnormals_daz": interval(3, raw(tiny), raw(2.2e-308)) + interval(0, raw(-tiny)) + raw(tiny)
    + u8(0) + u8(1) + segment_tail([tiny, 0, 0], [0, 0, 0], [0, 0, tiny], 0, tiny) + u8(1),
    "signed_zeros": interval(2 | 0x80, raw(-0.0)) + interval(2, raw(0.0)) + raw(-0.0)
    + u8(1) + u8(0) + segment_tail([0, -0.0, 0], [-0.0, 0, 0], [0, 0, 0], 1, 0.0) + u8(3),
    "infinities": interval(3, special(3), special(2)) + interval(3, raw(-1.0), special(2)) + special(2)
    + u8(3) + u8(1) + segment_tail([1, 1, 1], [0, 0, 0], [1, 0, 0], 0, 1.0) + u8(5),
    "nan": interval(0, special(4)) + interval(3, raw(1.0), special(4)) + special(4) + u8(0) + u8(0) + u8(2),
    "huge": interval(3, raw(1e308), raw(1.7976931348623157e308)) + interval(3, raw(-1e308), raw(1e300)) + raw(1e308)
    + u8(2) + u8(3) + segment_tail([1e300, -1e300, 1e300], [-1e300, 1e300, 0], [1e300, 1e300, -1e300], 0, 1e300)
    + u8(6),
    "sin_near_extremum": interval(1, raw(math.pi / 2)) + interval(3, raw(-math.pi), raw(math.pi)) + raw(math.pi)
    + u8(0) + u8(1) + u8(4),
    "sin_huge_argument": interval(3, raw(1e22), raw(1e22 + 2 ** 21)) + interval(0, raw(-3.5)) + raw(1e22)
    + u8(3) + u8(0) + u8(7),
    "atan2_branch_cut": interval(3, raw(-0.0), raw(1e-300)) + interval(3, raw(-2.0), raw(-1.0)) + raw(-1.0)
    + u8(0) + u8(1) + u8(2),
    "division_near_zero": interval(3, raw(1.0), raw(2.0)) + interval(3, raw(tiny), raw(1e-300)) + raw(2.0)
    + u8(1) + u8(0) + u8(0),
    "utm_segment": interval(3, raw(4.5e6), raw(4.6e6)) + interval(3, raw(6e5), raw(6.1e5)) + raw(4.5e6)
    + u8(2) + u8(3) + segment_tail([5.0e5, 4.2e6, -100], [4.9e5, 4.1e6, -50], [5.2e5, 4.3e6, -200], 0, 25.0)
    + u8(1),
}

# ---- certifier ----------------------------------------------------------------------------------
def frac(mode_byte, fraction):  # a coordinate: mode byte (not 7 mod 8) and 16-bit fraction
    return u8(mode_byte) + u16(int(round(fraction * 65535)))


def raw_coordinate(v):
    return u8(7) + f64(v)


def point(fx, fy, fz):
    return frac(0, fx) + frac(0, fy) + frac(0, fz)


def option(fraction):
    return u8(0) + u16(int(round(fraction * 65535)))


def u_samples(*fs):
    return b"".join(u16(int(round(f * 65535))) for f in fs)


def free_route(points, hostile):
    n = len(points)
    return u8(0) + u8(4 * (n - 1)) + b"".join(point(*p) for p in points) + u_samples(0.1, 0.4, 0.6, 0.9) + u8(hostile)


certifier_seeds = {
    "straight_mid_depth": free_route([(0.25, 0.25, 0.6), (0.5, 0.5, 0.6), (0.75, 0.75, 0.6)], 0),
    "one_point_shallow": free_route([(0.5, 0.5, 0.95)], 3),
    "zigzag_deep": free_route([(0.2, 0.8, 0.1), (0.4, 0.2, 0.05), (0.6, 0.8, 0.1), (0.8, 0.2, 0.05)], 5),
    "outside_region": free_route([(1.0, 1.0, 1.0), (0.0, 0.0, 0.0)], 1),
    "raw_nan_point": u8(0) + u8(0) + raw_coordinate(float("nan")) + frac(0, 0.5) + frac(0, 0.5) + u8(2),
    "custom_options": u8(3) + option(0.5) + option(0.0) + option(0.5) + option(0.5) + option(0.5) + option(0.5)
    + option(0.5) + u8(2) + u8(8) + u16(512) + u8(4) + point(0.3, 0.3, 0.5) + point(0.6, 0.6, 0.5)
    + u_samples(0.2, 0.5, 0.7, 1.0) + u8(0),
    "invalid_options": u8(3) + u8(7) + f64(-1.0) + option(0.5) + option(0.5) + option(0.5) + option(0.5)
    + option(0.5) + option(0.5) + u8(0) + u8(22) + u16(0),
    "arbitrary_knots": u8(0) + u8(3) + b"".join(point(0.1 * i + 0.2, 0.5, 0.5) for i in range(4))
    + b"".join(u8(s) for s in (0, 0, 0, 0, 1, 1, 1, 1)) + u_samples(0.0, 0.3, 0.6, 1.0) + u8(4),
    "repeated_raw_knots": u8(0) + u8(7) + b"".join(point(0.1 * i + 0.1, 0.4, 0.5) for i in range(5))
    + u8(0) + u8(0) + u8(0) + u8(0) + u8(7) + f64(1e300) + u8(1) + u8(2) + u8(3) + u8(1) + u_samples(0.5, 0.5, 0.5, 0.5)
    + u8(6),
}

# ---- c_api ----------------------------------------------------------------------------------------
def route(points):
    return u8(len(points)) + b"".join(point(*p) for p in points)


c_api_seeds = {
    "evaluate_certify": u8(0) + route([(0.3, 0.3, 0.4), (0.5, 0.5, 0.4), (0.7, 0.7, 0.4)])
    + u8(2) + route([(0.3, 0.3, 0.4), (0.5, 0.5, 0.4), (0.7, 0.7, 0.4)]) + u8(1) + u8(20) + u8(0),
    "errors_and_nulls": u8(5) + struct.pack("<i", -7) + u8(0x40) + route([(0.5, 0.5, 0.5)])
    + u8(0) + u8(0) + u8(3) + u8(0) + u8(7) + f64(float("nan")) + u8(0) + u8(3),
    "raw_coordinates": u8(1) + u8(2) + raw_coordinate(float("inf")) + frac(0, 0.5) + frac(0, 0.5)
    + raw_coordinate(1e300) + raw_coordinate(-0.0) + raw_coordinate(5e-324) + u8(5),
    "load_names": u8(4) + u8(0) + u8(0) + u8(64) + u8(4) + u8(1) + u8(3) + b"xyz" + u8(1) + u8(4) + u8(2) + u8(8)
    + b"../a.jso" + u8(255) + u8(4) + u8(6) + u8(4) + b"none" + u8(0),
    "certify_many_radii": b"".join(u8(2) + route([(0.4, 0.4, 0.3)]) + u8(7) + f64(1.5 + k) + u8(0) for k in range(6))
    + u8(1),
    "certify_bad_property": u8(3) + route([(0.5, 0.4, 0.2), (0.6, 0.6, 0.2)]) + u8(2) + struct.pack("<b", -3)
    + u8(3) + route([(0.5, 0.4, 0.2)]) + u8(0) + struct.pack("<b", 8) + u8(2),
}

write("interval_kernel", interval_seeds)
write("certifier", certifier_seeds)
write("c_api", c_api_seeds)
print("wrote", len(interval_seeds), len(certifier_seeds), len(c_api_seeds), "seeds", file=sys.stderr)
