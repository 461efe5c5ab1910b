#!/usr/bin/env python3
"""Fits blend arithmetic models to f01_blend's output (fixedgl probe analysis, own code).
Usage: ./f01_blend > f01.txt; python3 f01_fit.py f01.txt"""
import sys, struct
from collections import defaultdict

def f32(x): return struct.unpack('f', struct.pack('f', x))[0]
def q8(c):  # float -> byte as llvmpipe (round half even of f32 product)
    c = min(max(c, 0.0), 1.0)
    return int(round(f32(f32(c) * 255.0)))

GL = dict(ZERO=0, ONE=1, SRC_COLOR=0x300, ONE_MINUS_SRC_COLOR=0x301, SRC_ALPHA=0x302,
          ONE_MINUS_SRC_ALPHA=0x303, DST_ALPHA=0x304, ONE_MINUS_DST_ALPHA=0x305, DST_COLOR=0x306,
          ONE_MINUS_DST_COLOR=0x307, SRC_ALPHA_SATURATE=0x308, CONSTANT_COLOR=0x8001,
          ONE_MINUS_CONSTANT_COLOR=0x8002, CONSTANT_ALPHA=0x8003, ONE_MINUS_CONSTANT_ALPHA=0x8004)
NAME = {v: k for k, v in GL.items()}
EQ = {0x8006: 'ADD', 0x800a: 'SUB', 0x800b: 'REVSUB', 0x8007: 'MIN', 0x8008: 'MAX'}
CONST = [0.3, 0.61, 0.77, 0.45]

def factor(f, ch, s, d, k, one):
    """factor for channel ch; s, d, k in the model's units (one = 1.0 or 255)."""
    a = 3
    if f == 0: return 0
    if f == 1: return one
    if f == 0x300: return s[ch]
    if f == 0x301: return one - s[ch]
    if f == 0x302: return s[a]
    if f == 0x303: return one - s[a]
    if f == 0x304: return d[a]
    if f == 0x305: return one - d[a]
    if f == 0x306: return d[ch]
    if f == 0x307: return one - d[ch]
    if f == 0x308: return one if ch == 3 else min(s[a], one - d[a])
    if f == 0x8001: return k[ch]
    if f == 0x8002: return one - k[ch]
    if f == 0x8003: return k[a]
    if f == 0x8004: return one - k[a]
    raise ValueError(f)

def combine(eq, x, y, lo, hi):
    if eq == 'ADD': r = x + y
    elif eq == 'SUB': r = x - y
    elif eq == 'REVSUB': r = y - x
    return min(max(r, lo), hi)

def model_float(sr, dr, sa, da, eq, src, dst):
    s = [f32(v) for v in src]; d = [v / 255.0 for v in dst]
    out = []
    for ch in range(4):
        sf, df = (sr, dr) if ch < 3 else (sa, da)
        if eq == 'MIN': r = min(s[ch], d[ch])
        elif eq == 'MAX': r = max(s[ch], d[ch])
        else: r = combine(eq, s[ch] * factor(sf, ch, s, d, CONST, 1.0), d[ch] * factor(df, ch, s, d, CONST, 1.0), 0.0, 1.0)
        out.append(q8(r))
    return out

def mul8_exact(a, b):  # round(a*b/255), half up
    return (a * b + 127) // 255
def mul8_lp(a, b):  # (t + (t >> 8) + 0x80) >> 8 with t = a*b
    t = a * b
    return (t + (t >> 8) + 0x80) >> 8
def mul8_trunc(a, b):
    t = a * b
    return (t + (t >> 8)) >> 8

def model_int(mul):
    def m(sr, dr, sa, da, eq, src, dst):
        s = [q8(v) for v in src]; d = list(dst); k = [q8(v) for v in CONST]
        out = []
        for ch in range(4):
            sf, df = (sr, dr) if ch < 3 else (sa, da)
            if eq == 'MIN': r = min(s[ch], d[ch])
            elif eq == 'MAX': r = max(s[ch], d[ch])
            else: r = combine(eq, mul(s[ch], factor(sf, ch, s, d, k, 255)), mul(d[ch], factor(df, ch, s, d, k, 255)), 0, 255)
            out.append(r)
        return out
    return m

MODELS = {'float': model_float, 'int-exact': model_int(mul8_exact), 'int-lp': model_int(mul8_lp), 'int-trunc': model_int(mul8_trunc)}

stats = defaultdict(lambda: defaultdict(lambda: [0, 0, 0]))  # cfg -> model -> [channels off, max err, total]
for line in open(sys.argv[1]):
    p = line.split()
    sr, dr, sa, da, eq = (int(v, 16) for v in p[:5])
    src = [float(v) for v in p[5:9]]; dst = [int(v) for v in p[9:13]]; res = [int(v) for v in p[13:17]]
    key = (NAME[sr], NAME[dr], NAME[sa], NAME[da], EQ[eq])
    for name, m in MODELS.items():
        got = m(sr, dr, sa, da, EQ[eq], src, dst)
        st = stats[key][name]
        for g, r in zip(got, res):
            st[2] += 1
            if g != r:
                st[0] += 1
                st[1] = max(st[1], abs(g - r))
for key, ms in stats.items():
    print(' '.join(key[:2]) + (' sep ' + ' '.join(key[2:4]) if key[2:4] != key[:2] else '') + ' ' + key[4] + ': ' +
          '  '.join(f'{n} {v[0]}/{v[2]} max {v[1]}' for n, v in ms.items()))
