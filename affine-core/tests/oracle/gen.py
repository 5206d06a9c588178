#!/usr/bin/env python3
"""Writes `values.txt`: the reference values of `tests/oracle.rs`, from mpmath.

For each function, the inputs come from a xorshift64 generator that
`tests/oracle.rs` reproduces bit for bit (only exact float operations:
uniform floats from 53 random bits, sums and products rounded once, powers of
two from their bits). For each input the exact result is computed at 256 bits
(plus 3 bits for each binade an argument lies below 1) and again at twice
that (they must agree), rounded to the nearest f64 (ties to
even, subnormals, overflow to infinity), and written as 16 hex digits of its
bits plus one character: `=` if the exact value is that float, `+` if it lies
above it, `-` below. So each line gives the tight enclosure of the exact value
too: `[r, r]`, `[r, next_up(r)]` or `[next_down(r), r]`.

Run from this folder: `python3 gen.py > values.txt` (needs `pip install mpmath`).
"""
import math
import struct
import sys

import mpmath
from mpmath import mp, mpf

MASK = (1 << 64) - 1
N = 1000  # points per function


class Rng:
    def __init__(self, seed):
        self.s = seed

    def next(self):
        x = self.s
        x ^= (x << 13) & MASK
        x ^= x >> 7
        x ^= (x << 17) & MASK
        self.s = x
        return x

    def unit(self):
        return (self.next() >> 11) * 2.0 ** -53

    def uni(self, a, b):
        return a + (b - a) * self.unit()

    def bits(self):
        while True:
            v = struct.unpack('<d', struct.pack('<Q', self.next()))[0]
            if math.isfinite(v):
                return v

    def tiny(self, lo, hi):
        """2^-k for k uniform in lo..=hi."""
        k = lo + self.next() % (hi - lo + 1)
        return math.ldexp(1.0, -k)


FRAC_PI_2 = math.pi / 2


def inputs(name, i, r):
    """The i-th input of `name`: a tuple of floats (tests/oracle.rs: `input`)."""
    c = i % 4
    # One branch per case: only the chosen case may draw random numbers.
    if name == 'exp':
        if c == 0:
            return (r.uni(-745.5, 709.9),)
        if c == 1:
            return (r.bits(),)
        if c == 2:
            return (r.uni(-1.0, 1.0) * r.tiny(0, 60),)
        return (r.uni(-20.0, 20.0),)
    if name in ('ln', 'log2', 'log10'):
        if c == 0:
            return (abs(r.bits()),)
        if c == 1:
            return (1.0 + r.uni(-1.0, 1.0) * r.tiny(1, 52),)
        if c == 2:
            return (r.uni(0.0, 100.0),)
        return (r.uni(0.0, 1.0) * r.tiny(0, 1000),)
    if name in ('sin', 'cos', 'tan'):
        if c == 0:
            return (r.bits(),)
        if c == 1:
            return (r.uni(-1e4, 1e4),)
        if c == 2:
            k = float(r.next() % 2001) - 1000.0
            return (k * FRAC_PI_2 + r.uni(-1.0, 1.0) * r.tiny(20, 60),)
        return (r.uni(-1.0, 1.0) * r.tiny(0, 1000),)
    if name in ('asin', 'acos'):
        if c == 0:
            return (r.uni(-1.0, 1.0),)
        if c == 1:
            return (1.0 - r.unit() * r.tiny(0, 52),)
        if c == 2:
            return (-1.0 + r.unit() * r.tiny(0, 52),)
        return (r.uni(-1.0, 1.0) * r.tiny(0, 1000),)
    if name == 'atan':
        if c == 0:
            return (r.bits(),)
        if c == 1:
            return (r.uni(-10.0, 10.0),)
        if c == 2:
            return (r.uni(-1.0, 1.0) * r.tiny(0, 1000),)
        return (r.uni(-1e17, 1e17),)
    if name == 'atan2':
        if c == 0:
            return (r.bits(), r.bits())
        if c == 1:
            return (r.uni(-10.0, 10.0), r.uni(-10.0, 10.0))
        if c == 2:
            return (r.uni(-1.0, 1.0) * r.tiny(0, 60), r.uni(-1.0, 1.0))
        return (r.uni(-1.0, 1.0), r.uni(-1.0, 1.0) * r.tiny(0, 60))
    if name == 'pow':
        if c == 0:
            return (r.uni(0.0, 10.0), r.uni(-50.0, 50.0))
        if c == 1:
            return (1.0 + r.uni(-1.0, 1.0) * r.tiny(10, 40), r.uni(-1.0, 1.0) / r.tiny(20, 40))
        if c == 2:
            return (r.uni(-10.0, -0.01), float(r.next() % 41) - 20.0)
        return (abs(r.bits()), r.uni(-2.0, 2.0))
    raise ValueError(name)


FUNCTIONS = ['exp', 'ln', 'log2', 'log10', 'sin', 'cos', 'tan', 'asin', 'acos', 'atan', 'atan2', 'pow']


def exact(name, a):
    x = mpf(a[0])
    if name == 'exp':
        return mpmath.exp(x)
    if name == 'ln':
        return mpmath.log(x) if a[0] > 0 else None
    if name == 'log2':
        return mpmath.log(x, 2) if a[0] > 0 else None
    if name == 'log10':
        return mpmath.log10(x) if a[0] > 0 else None
    if name == 'sin':
        return mpmath.sin(x)
    if name == 'cos':
        return mpmath.cos(x)
    if name == 'tan':
        return mpmath.tan(x)
    if name == 'asin':
        return mpmath.asin(x)
    if name == 'acos':
        return mpmath.acos(x)
    if name == 'atan':
        return mpmath.atan(x)
    if name == 'atan2':
        return mpmath.atan2(x, mpf(a[1]))
    if name == 'pow':
        return mpmath.power(x, mpf(a[1]))
    raise ValueError(name)


def round_nearest(v):
    """(the f64 nearest the mpf v, '=' / '+' / '-' for v equal / above / below it)."""
    if v == 0:
        return 0.0, '='
    _, e = mpmath.frexp(v)  # v = m 2^e, 1/2 <= |m| < 1
    q = max(int(e) - 53, -1074)  # the exponent of one ulp
    n = int(mpmath.nint(mpmath.ldexp(v, -q)))  # ties to even
    try:
        f = math.ldexp(n, q)  # exact: n has at most 53 bits (54 when it rounded up to 2^53)
    except OverflowError:  # at or past 2^1024 after rounding
        f = math.copysign(math.inf, n)
    if math.isinf(f):
        return f, '-' if f > 0 else '+'
    d = v - mpf(f)
    return f, '=' if d == 0 else ('+' if d > 0 else '-')


def main():
    out = sys.stdout
    out.write('# Reference values for tests/oracle.rs, written by gen.py (mpmath %s, 256+ and twice as many bits).\n' % mpmath.__version__)
    for fi, name in enumerate(FUNCTIONS):
        r = Rng(0x9E3779B97F4A7C15 ^ (fi + 1))
        out.write('%s %d\n' % (name, N))
        for i in range(N):
            a = inputs(name, i, r)
            # Tiny arguments put the deviation from the leading term (1 + x,
            # x - x^3/6, ...) far below 2^-256: 3 bits more per binade below 1.
            base = 256 + 3 * max(max(0, -math.frexp(t)[1]) for t in a)
            got = []
            for prec in (base, 2 * base):
                mp.prec = prec
                v = exact(name, a)
                if v is None or isinstance(v, mpmath.mpc):
                    got.append(None)
                else:
                    got.append(round_nearest(v))
            assert got[0] == got[1], (name, a, got)
            if got[0] is None:
                out.write('nan\n')
            else:
                f, d = got[0]
                out.write('%016x%s\n' % (struct.unpack('<Q', struct.pack('<d', f))[0], d))


if __name__ == '__main__':
    main()
