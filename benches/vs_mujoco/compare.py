"""Time haul and MuJoCo side by side on the same scenes, interleaved, and print a markdown table.

usage: compare.py --models DIR --haul LABEL=STEP_COST_BIN [--haul ...] [--rounds N] [--seconds S]
                  [--out DIR]

Each round runs, one after the other: every haul build's `step_cost --runs 1 --seconds S` (its
four scenes, sim/src/scenes.rs, each from a fresh world), then every MuJoCo model of
build_mjcf.py for S simulated seconds from the half-sitting keyframe (`mj_step(m, d, nstep)`, the
loop in C, one thread). A load change on the shared machine thus hits every entry of a round.
µs per step = wall time (and the stepping thread's CPU time) of the whole run / steps; the
tables give min / median over the rounds.
Raw results: OUT/results.json; the table: OUT/table.md (and stdout).
"""
import argparse, json, os, platform, statistics, subprocess, sys, time

import mujoco

# (haul scene, MuJoCo model without sensors, MuJoCo model with haul's sensors, what it is)
ROWS = [
    ('standing', 'hrp2_stand.xml', 'hrp2_stand_sensors.xml', 'standing, half-sitting'),
    ('box_in_front', 'hrp2_stand_box20.xml', 'hrp2_stand_box20_sensors.xml',
     'standing, 20 kg box resting 0.45 m ahead'),
    ('holding_20kg', None, None, 'holding a 20 kg box in both hands, off the floor'),
    ('pushing_20kg', None, None, 'sliding a 20 kg box on the floor, both hands, ±3 cm at 0.5 Hz'),
]


def mujoco_run(m, seconds):
    """One fresh run of `seconds`: wall and thread-CPU µs per step, and sanity numbers."""
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key('half_sitting').id)
    mujoco.mj_forward(m, d)
    n = int(round(seconds / m.opt.timestep))
    box0 = d.xpos[m.body('box20').id].copy() if m.nbody > 32 else None
    t0 = time.perf_counter(); c0 = time.thread_time()
    mujoco.mj_step(m, d, n)
    wall = time.perf_counter() - t0; cpu = time.thread_time() - c0
    out = {'us_per_step': wall / n * 1e6, 'cpu_us_per_step': cpu / n * 1e6,
           'waist_z_end_m': float(d.xpos[m.body('BODY').id][2])}
    if box0 is not None:
        out['box_moved_m'] = float(((d.xpos[m.body('box20').id] - box0) ** 2).sum() ** 0.5)
    return out


def load():
    return ' '.join(f'{x:.2f}' for x in os.getloadavg())


def cpu_model():
    try:
        for line in open('/proc/cpuinfo'):
            if line.startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or 'unknown'


def fmt(values):
    if not values:
        return '—'
    return f'{min(values):.1f} / {statistics.median(values):.1f}'


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--models', required=True)
    ap.add_argument('--haul', action='append', required=True, help='LABEL=PATH of step_cost')
    ap.add_argument('--rounds', type=int, default=5)
    ap.add_argument('--seconds', type=float, default=10.0)
    ap.add_argument('--out', default='.')
    a = ap.parse_args()
    hauls = [h.split('=', 1) for h in a.haul]
    names = sorted({r[1] for r in ROWS if r[1]} | {r[2] for r in ROWS if r[2]})
    models = {n: mujoco.MjModel.from_xml_path(os.path.join(a.models, n)) for n in names}
    haul_res = {label: {} for label, _ in hauls}  # label -> scene -> [run json]
    mj_res = {n: [] for n in names}
    load_before = load()
    for r in range(a.rounds):
        for label, path in hauls:
            p = subprocess.run([path, '--runs', '1', '--seconds', str(a.seconds)],
                               check=True, capture_output=True, text=True)
            for line in p.stdout.splitlines():
                j = json.loads(line)
                haul_res[label].setdefault(j['scene'], []).append(j)
        for n in names:
            mj_res[n].append(mujoco_run(models[n], a.seconds))
        print(f'round {r + 1}/{a.rounds} done, load {load()}', file=sys.stderr, flush=True)
    load_after = load()

    def haul_us(label, scene, key):
        return [j[key] for j in haul_res[label].get(scene, [])]

    def mj_us(n, key):
        return [x[key] for x in mj_res[n]] if n else []

    def table(hkey, mkey):
        head = '| scene | ' + ' | '.join(f'haul {label}' for label, _ in hauls) + \
               ' | MuJoCo | MuJoCo + haul\'s sensors | haul / MuJoCo+sensors (min) |'
        lines = [head, '|' + '---|' * (len(hauls) + 4)]
        for scene, mj, mjs, what in ROWS:
            cells = [fmt(haul_us(label, scene, hkey)) for label, _ in hauls]
            ratio = '—'
            h0 = haul_us(hauls[0][0], scene, hkey)
            if mjs and h0:
                ratio = f'{min(h0) / min(mj_us(mjs, mkey)):.1f}x'
            lines.append(f'| {what} (`{scene}`) | ' + ' | '.join(cells) +
                         f' | {fmt(mj_us(mj, mkey))} | {fmt(mj_us(mjs, mkey))} | {ratio} |')
        return '\n'.join(lines)

    checks = []
    for label, _ in hauls:
        for scene, runs in haul_res[label].items():
            bad = [j['ok'] for j in runs if j['ok'] is not True]
            if bad:
                checks.append(f'haul {label} {scene}: {bad[0]}')
    for n, runs in mj_res.items():
        z = min(x['waist_z_end_m'] for x in runs)
        if z < 0.5:
            checks.append(f'MuJoCo {n}: waist at {z:.3f} m, fell')
    settings = (f'µs per 1 ms step (wall time, then CPU time), min / median over {a.rounds} interleaved rounds of {a.seconds:g} s '
                f'simulated each (f64, one thread). MuJoCo {mujoco.__version__} (`mj_step` with nstep, '
                f'Newton, 100 iterations, Euler); haul `sim/examples/step_cost` (release, every sensor '
                f'measured each step). {os.cpu_count()} cores ({cpu_model()}), load average '
                f'{load_before} before, {load_after} after. '
                f'{time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}.')
    table = ('Wall time:\n\n' + table('min_us', 'us_per_step') + '\n\nCPU time of the stepping thread '
             '(what a loaded machine disturbs less):\n\n' + table('cpu_min_us', 'cpu_us_per_step') +
             '\n\n' + settings + '\n')
    if checks:
        table += '\n**Checks failed:** ' + '; '.join(checks) + '\n'
    os.makedirs(a.out, exist_ok=True)
    open(os.path.join(a.out, 'table.md'), 'w').write(table)
    json.dump({'haul': haul_res, 'mujoco': mj_res, 'load_before': load_before,
               'load_after': load_after}, open(os.path.join(a.out, 'results.json'), 'w'), indent=1)
    print(table)
    return 1 if checks else 0


if __name__ == '__main__':
    sys.exit(main())
