#!/usr/bin/python3
"""Compare two time folders grain by grain and pair by pair (by ids), as the parallel tests do.

    compareFrames.py A B [--relative TOL] [--force-floor F]

A and B are time folders (particles.vtp, contacts.vtp). Exit 0 where the two hold the same grains
(ids) with the same position, velocity, angular velocity, force and radius, and the same pairs
with the same normal and tangential force, spring and bridge: bit for bit by default, else within
TOL times the largest magnitude of each array over the frame (a contact network's forces span
decades: a weak pair's force is compared at the strongest's scale). With --force-floor F the
forces (force, normalForce, tangentialForce) may differ by F newtons besides: the floor a contact
spring puts on agreement, k_n times the positions' round-off (two runs whose positions differ by
one ulp, 1.7e-18 m at 1.5 cm, differ by 1.7e-12 N in a 1e6 N/m contact). Prints the largest
differences. Reads the files with VTK's Python module (Debian's python3-vtk9).
"""
import sys

import vtk


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        raise SystemExit(f'FAIL: {path} cannot be read')
    return r.GetOutput()


def column(data, name):
    a = data.GetArray(name)
    if a is None:
        raise SystemExit(f'FAIL: array {name} missing')
    return [a.GetTuple(k) for k in range(a.GetNumberOfTuples())]


def grains(folder):
    d = read(folder + '/particles.vtp')
    ids = [int(t[0]) for t in column(d.GetPointData(), 'id')]
    fields = {n: column(d.GetPointData(), n) for n in ['velocity', 'angularVelocity', 'force', 'radius']}
    fields['position'] = [d.GetPoint(k) for k in range(d.GetNumberOfPoints())]
    return {i: {n: v[k] for n, v in fields.items()} for k, i in enumerate(ids)}


def pairs(folder):
    d = read(folder + '/contacts.vtp')
    c = d.GetCellData()
    ids = column(c, 'ids')
    names = [n for n in ['normalForce', 'tangentialForce', 'tangentialSpring', 'bridge', 'rollingTorque'] if c.GetArray(n) is not None]
    fields = {n: column(c, n) for n in names}
    out = {}
    for k, (a, b) in enumerate(ids):
        a, b = int(a), int(b)
        sign = 1.0 if a < b else -1.0  # vectors seen from the lower id
        entry = {}
        for n in names:
            v = fields[n][k]
            entry[n] = tuple(sign * x for x in v) if n in ('tangentialForce', 'tangentialSpring', 'rollingTorque') else v
        key = (min(a, b), max(a, b))
        if key in out:
            raise SystemExit(f'FAIL: {folder}: pair {key} twice')
        out[key] = entry
    return out


FORCES = ('force', 'normalForce', 'tangentialForce')


def compare(what, a, b, tolerance, forceFloor):
    names = next(iter(a.values())).keys() if a else []
    failed = []
    for n in names:
        largest = max((abs(x) for e in a.values() for x in e[n]), default=0.0)
        worst = max((abs(x - y) for k in a for x, y in zip(a[k][n], b[k][n])), default=0.0)
        print(f'{what} {n}: largest difference {worst:.3g} (largest magnitude {largest:.3g})')
        if worst > tolerance * largest + (forceFloor if n in FORCES else 0.0):
            failed.append(f'{what} {n}')
    return failed


def main():
    args = sys.argv[1:]
    tolerance = 0.0
    if '--relative' in args:
        at = args.index('--relative')
        tolerance = float(args[at + 1])
        del args[at:at + 2]
    forceFloor = 0.0
    if '--force-floor' in args:
        at = args.index('--force-floor')
        forceFloor = float(args[at + 1])
        del args[at:at + 2]
    if len(args) != 2:
        raise SystemExit(__doc__)
    ga, gb = grains(args[0]), grains(args[1])
    if ga.keys() != gb.keys():
        raise SystemExit(f'FAIL: the grains differ ({len(ga)} and {len(gb)}; {len(ga.keys() ^ gb.keys())} ids in one only)')
    pa, pb = pairs(args[0]), pairs(args[1])
    if pa.keys() != pb.keys():
        raise SystemExit(f'FAIL: the pairs differ ({len(pa)} and {len(pb)}; {len(pa.keys() ^ pb.keys())} in one only)')
    print(f'{len(ga)} grains and {len(pa)} pairs in both')
    failed = compare('grains', ga, gb, tolerance, forceFloor) + compare('pairs', pa, pb, tolerance, forceFloor)
    if failed:
        raise SystemExit('FAIL: ' + ', '.join(failed))
    print('OK')


main()
