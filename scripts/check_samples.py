#!/usr/bin/python3
"""Independent check of planned throws' 1 kHz samples (throw-plan / throw-traj --samples).

Forward kinematics is computed here from the URDF's joint origins and axes with NumPy (not KDL,
not throwkit's chain), and every limit is checked on the samples themselves:

  joints      q within [lower, upper]; |dq| <= velocity; |ddq| <= joint_acceleration_max;
              |ddq(t+h) - ddq(t)| / h <= joint_jerk_max (the mean jerk over a tick)
  tip         |p(t+h) - p(t)| / h <= cartesian_speed_max (mean speed over a tick);
              |p(t+h) - 2 p(t) + p(t-h)| / h^2 <= cartesian_acceleration_max;
              rotation angle of R(t)^T R(t+h) / h <= cartesian_rotation_speed_max
  release     the sample of phase 'release' falls on a tick of the rate
  scene       every point of the arm's axes (the segments between consecutive link origins of the
              chain, 20 points each) stays above the ground and outside the mount block, except
              the links that sit on the mount (before the second joint)

Usage: check_samples.py SAMPLES.csv URDF LIMITS BASE_LINK TIP_LINK GROUND_Z MOUNT_X MOUNT_Y [RATE]
Prints one line 'check_samples: N passed, M failed' (a throw passes when every check holds) and,
per failed throw, the first broken check. Exit 0 when none failed, 1 otherwise, 2 on bad usage.
"""
import sys
import xml.etree.ElementTree as ET

import numpy as np

# Relative slack for limits sampled at a tick (the planner holds them with a 1e-6 rounding guard).
SLACK = 1e-6
# Finite differences of positions see the mean over a tick; second differences mix two ticks.
ACC_SLACK = 1e-2


def rot_rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def chain(urdf, base, tip):
    """Joints from base to tip: (type, origin R, origin t, axis, lower, upper, velocity)."""
    root = ET.parse(urdf).getroot()
    by_child = {j.find('child').get('link'): j for j in root.findall('joint')}
    path = []
    link = tip
    while link != base:
        j = by_child[link]
        path.append(j)
        link = j.find('parent').get('link')
    out = []
    for j in reversed(path):
        o = j.find('origin')
        xyz = np.array([float(v) for v in (o.get('xyz', '0 0 0') if o is not None else '0 0 0').split()])
        rpy = [float(v) for v in (o.get('rpy', '0 0 0') if o is not None else '0 0 0').split()]
        ax = j.find('axis')
        axis = np.array([float(v) for v in (ax.get('xyz') if ax is not None else '1 0 0').split()])
        lim = j.find('limit')
        rng = (float(lim.get('lower')), float(lim.get('upper')), float(lim.get('velocity'))) if lim is not None else (0, 0, 0)
        out.append((j.get('type'), rot_rpy(*rpy), xyz, axis) + rng)
    return out


def profile(path):
    vals = {}
    for line in open(path):
        line = line.split('#')[0].strip()
        if '=' in line:
            k, v = (s.strip() for s in line.split('=', 1))
            vals[k] = v
    num = lambda k: np.array([float(x) for x in vals[k].split(',')]) if k in vals else None
    return num


def rot_axis_batch(axis, angles):
    a = axis / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3)[None] + s * k[None] + (1 - c) * (k @ k)[None]


def frames(joints, q):
    """For N configurations q (N x n): every link origin along the chain (N x L x 3, the base
    first), the tip rotations (N x 3 x 3), and the index of the first moving link."""
    N = q.shape[0]
    R = np.repeat(np.eye(3)[None], N, axis=0)
    t = np.zeros((N, 3))
    pts, k, first_moving = [t.copy()], 0, None
    for (kind, oR, ot, axis, *_rest) in joints:
        t = t + R @ ot
        R = R @ oR
        if kind in ('revolute', 'continuous'):
            R = R @ rot_axis_batch(axis, q[:, k])
            if first_moving is None:
                first_moving = len(pts)
            k += 1
        pts.append(t.copy())
    return np.stack(pts, axis=1), R, first_moving


def main(argv):
    if len(argv) not in (9, 10):
        print(__doc__.strip().splitlines()[-4], file=sys.stderr)
        return 2
    samples, urdf, limits, base, tip = argv[1:6]
    ground, mx, my = float(argv[6]), float(argv[7]) / 2, float(argv[8]) / 2
    rate = float(argv[9]) if len(argv) == 10 else 1000.0
    h = 1.0 / rate
    joints = chain(urdf, base, tip)
    moving = [j for j in joints if j[0] in ('revolute', 'continuous')]
    n = len(moving)
    qlo = np.array([j[4] for j in moving])
    qhi = np.array([j[5] for j in moving])
    vmax = np.array([j[6] for j in moving])
    prof = profile(limits)
    amax, jmax = prof('joint_acceleration_max'), prof('joint_jerk_max')
    cv = float(prof('cartesian_speed_max')[0]) if prof('cartesian_speed_max') is not None else np.inf
    ca = float(prof('cartesian_acceleration_max')[0]) if prof('cartesian_acceleration_max') is not None else np.inf
    cw = float(prof('cartesian_rotation_speed_max')[0]) if prof('cartesian_rotation_speed_max') is not None else np.inf

    with open(samples) as f:
        header = f.readline().strip().split(',')
    col = {c: i for i, c in enumerate(header)}
    phase = np.loadtxt(samples, delimiter=',', skiprows=1, usecols=[col['phase']], dtype=str, ndmin=1)
    data = np.loadtxt(samples, delimiter=',', skiprows=1, usecols=[i for i, c in enumerate(header) if c != 'phase'], ndmin=2)
    numeric = [c for c in header if c != 'phase']
    nc = {c: i for i, c in enumerate(numeric)}
    throws = data[:, nc['throw']].astype(int)
    passed, failed = 0, 0
    for k in np.unique(throws):
        rows = throws == k
        d = data[rows]
        ph = phase[rows]
        t = d[:, nc['t']]
        q = d[:, [nc['q%d' % (i + 1)] for i in range(n)]]
        dq = d[:, [nc['dq%d' % (i + 1)] for i in range(n)]]
        ddq = d[:, [nc['ddq%d' % (i + 1)] for i in range(n)]]
        why = None
        if (q < qlo - 1e-9).any() or (q > qhi + 1e-9).any():
            why = 'joint position outside its limits'
        elif (np.abs(dq) > vmax * (1 + SLACK)).any():
            why = 'joint speed above its limit: %.6g' % (np.abs(dq) / vmax).max()
        elif amax is not None and (np.abs(ddq) > amax * (1 + SLACK)).any():
            why = 'joint acceleration above its limit: %.6g' % (np.abs(ddq) / amax).max()
        elif jmax is not None and len(t) > 1 and (np.abs(np.diff(ddq, axis=0)) / h > jmax * (1 + SLACK)).any():
            why = 'joint jerk above its limit: %.6g' % (np.abs(np.diff(ddq, axis=0)) / h / jmax).max()
        if why is None:
            rel = np.nonzero(ph == 'release')[0]
            if len(rel) != 1 or abs(t[rel[0]] * rate - round(t[rel[0]] * rate)) > 1e-6:
                why = 'the release is not on a tick of %g Hz' % rate
        if why is None:
            pts, rots, first = frames(joints, q)
            tips = pts[:, -1]
            # the arm's axes: segments between consecutive link origins after the first moving link
            a, b = pts[:, first + 1:-1], pts[:, first + 2:]
            for sfrac in np.linspace(0, 1, 20):
                p = a + sfrac * (b - a)
                bad = (p[..., 2] < ground) | ((p[..., 2] < 0) & (np.abs(p[..., 0]) < mx) & (np.abs(p[..., 1]) < my))
                if bad.any():
                    i, j = np.argwhere(bad)[0]
                    pt = p[i, j]
                    why = 'the arm reaches %s at t = %.3f s (point %s)' % (
                        'the ground' if pt[2] < ground else 'the mount', t[i], np.round(pt, 3))
                    break
        if why is None and len(t) > 2:
            tips = np.array(tips)
            v = np.linalg.norm(np.diff(tips, axis=0), axis=1) / h
            a = np.linalg.norm(tips[2:] - 2 * tips[1:-1] + tips[:-2], axis=1) / h ** 2
            tr = np.einsum('nij,nij->n', rots[:-1], rots[1:])  # trace(R0^T R1)
            w = np.arccos(np.clip((tr - 1) / 2, -1, 1)) / h
            if v.max() > cv * (1 + 1e-3):
                why = 'tip speed %.6g m/s above %g' % (v.max(), cv)
            elif a.max() > ca * (1 + ACC_SLACK):
                why = 'tip acceleration %.6g m/s^2 above %g' % (a.max(), ca)
            elif w.max() > cw * (1 + 1e-3):
                why = 'tip rotation speed %.6g rad/s above %g' % (w.max(), cw)
        if why is None:
            passed += 1
        else:
            failed += 1
            print('check_samples: throw %d: %s' % (k, why))
    print('check_samples: %d passed, %d failed' % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
