"""Build the MuJoCo models of haul's benchmark scenes from haul's URDF, via MuJoCo's URDF importer.

usage: build_mjcf.py URDF OUT_DIR
writes OUT_DIR/hrp2_stand.xml, hrp2_stand_sensors.xml, hrp2_stand_box20.xml and
hrp2_stand_box20_sensors.xml (and hrp2_raw.xml, MuJoCo's import before the edits) and prints one
JSON line per model (sizes, mass).

Adapted from the project's yardstick material (../shared/perf/build_mjcf.py beside the
checkout). Edits on the imported MJCF, to match haul's sim (sim/src/robot/{servo,build,pose}.rs,
sim/src/world.rs, sim/src/scenes.rs):
  * timestep 0.001 s, gravity 9.81, f64 (MuJoCo's only precision), solver/cone/iterations left at
    MuJoCo defaults (Newton, pyramidal cone, 100 iterations, tol 1e-8), Euler integrator.
  * floor plane, friction 1 (haul: floor 1 x robot 1, product rule).
  * freejoint on BODY; the base placed so that the sole frames' midpoint is at the origin,
    soles on z = 0 (haul: robot::pose::start_base_pose).
  * the massless fixed frames (F/T sensors, IMU, grasp frames) become sites, not bodies.
  * armature = 1e-3 * effort per joint (haul: armature_per_effort 1e-3).
  * one position actuator per joint: kp = 300 * effort, kv = 0.004 * kp, force clamped to
    +-effort (haul: ServoGains default, MotorModel::ForceBased, max force = URDF effort).
  * robot geoms collide with the floor and the object only, never with each other
    (haul: groups.rs); parent-child filtering is moot then.
  * *_sensors: joint q/dq, force+torque at the 4 F/T sites, IMU quat/gyro/accel (what haul's
    World::measure computes every step; MuJoCo's force/torque/accelerometer sensors make
    mj_step call mj_rnePostConstraint).
  * *_box20: haul's scene box (sim/src/scenes.rs BOX20): 0.3 m cube, 20 kg, centre 0.45 m ahead
    on the floor, friction 0.5 against the floor (haul: 0.5 x floor 1; MuJoCo: the box's
    friction by priority).
  * keyframe "half_sitting" with qpos and ctrl at haul's half-sitting table (pose.rs).
"""
import json, os, sys, tempfile, xml.etree.ElementTree as ET

import mujoco

LEG = [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0]
RARM = [0.2618, -0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1]
LARM = [0.2618, 0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1]


def half_sitting(name):
    """haul's half-sitting angle of joint `name`, rad (sim/src/robot/pose.rs)."""
    for pre, tab in (('RLEG', LEG), ('LLEG', LEG), ('RARM', RARM), ('LARM', LARM)):
        if name.startswith(pre + '_JOINT'):
            return tab[int(name[len(pre) + 6:])]
    return 0.0


def raw_mjcf(urdf, out_dir, tmp):
    """MuJoCo's import of the URDF (visuals dropped, static bodies kept), as an element tree."""
    src = open(urdf).read().replace('<robot name="hrp2">',
        '<robot name="hrp2">\n  <mujoco><compiler discardvisual="true" fusestatic="false" '
        'balanceinertia="false"/></mujoco>', 1)
    path = os.path.join(tmp, 'hrp2_mj.urdf')
    open(path, 'w').write(src)
    m = mujoco.MjModel.from_xml_path(path)
    raw = os.path.join(out_dir, 'hrp2_raw.xml')
    mujoco.mj_saveLastXML(raw, m)
    return ET.parse(raw)


def build(urdf, out_dir, tmp, box=False, sensors=False):
    """The edited model (see the module doc) as an element tree."""
    tree = raw_mjcf(urdf, out_dir, tmp)
    root = tree.getroot()
    ET.SubElement(root, 'option', timestep='0.001', gravity='0 0 -9.81')
    root.remove(root.find('compiler'))
    root.insert(0, ET.Element('compiler', angle='radian', autolimits='true'))
    wb = root.find('worldbody')
    body = wb.find('body')
    parent_of = {c: p for p in root.iter() for c in p}
    for b in list(root.iter('body')):
        if b.find('joint') is None and b.find('inertial') is None and b is not body and len(b) == 0:
            p = parent_of[b]
            s = ET.Element('site', name=b.get('name'), pos=b.get('pos', '0 0 0'))
            if b.get('quat'):
                s.set('quat', b.get('quat'))
            p.remove(b)
            p.append(s)
    body.insert(0, ET.Element('freejoint', name='root'))
    for g in root.iter('geom'):
        g.set('contype', '1'); g.set('conaffinity', '0'); g.set('friction', '1 0.005 0.0001')
    wb.insert(0, ET.Element('geom', name='floor', type='plane', size='50 50 0.1',
                            contype='1', conaffinity='1', friction='1 0.005 0.0001'))
    if box:
        ob = ET.SubElement(wb, 'body', name='box20', pos='0.45 0 0.15')
        ET.SubElement(ob, 'freejoint', name='box20')
        ET.SubElement(ob, 'geom', type='box', size='0.15 0.15 0.15', mass='20',
                      contype='1', conaffinity='1', priority='1', friction='0.5 0.005 0.0001')
    act = ET.SubElement(root, 'actuator')
    names, q0 = [], []
    for j in root.iter('joint'):
        eff = float(j.get('actuatorfrcrange').split()[1])
        kp = 300.0 * eff
        j.set('armature', f'{1e-3 * eff:.6g}')
        ET.SubElement(act, 'position', name=j.get('name'), joint=j.get('name'),
                      kp=f'{kp:.6g}', kv=f'{0.004 * kp:.6g}', forcerange=f'{-eff} {eff}')
        names.append(j.get('name'))
        q0.append(half_sitting(j.get('name')))
    if sensors:
        sen = ET.SubElement(root, 'sensor')
        for n in names:
            ET.SubElement(sen, 'jointpos', joint=n); ET.SubElement(sen, 'jointvel', joint=n)
        for site in ('RLEG_FT', 'LLEG_FT', 'RARM_FT', 'LARM_FT'):
            ET.SubElement(sen, 'force', site=site); ET.SubElement(sen, 'torque', site=site)
        ET.SubElement(sen, 'framequat', objtype='site', objname='IMU')
        ET.SubElement(sen, 'gyro', site='IMU'); ET.SubElement(sen, 'accelerometer', site='IMU')
    tmp_xml = os.path.join(tmp, 'hrp2_tmp.xml')
    tree.write(tmp_xml)
    m = mujoco.MjModel.from_xml_path(tmp_xml)
    d = mujoco.MjData(m)
    d.qpos[:] = m.qpos0
    for n, q in zip(names, q0):
        d.qpos[m.jnt_qposadr[m.joint(n).id]] = q
    mujoco.mj_kinematics(m, d)
    mid = (d.site('RLEG_FT').xpos + d.site('LLEG_FT').xpos) / 2
    d.qpos[0:3] -= mid
    key = ET.SubElement(root, 'keyframe')
    ET.SubElement(key, 'key', name='half_sitting',
                  qpos=' '.join(f'{v:.9g}' for v in d.qpos),
                  ctrl=' '.join(f'{v:.9g}' for v in q0))
    return tree


MODELS = {  # file name -> (box, sensors)
    'hrp2_stand.xml': (False, False),
    'hrp2_stand_sensors.xml': (False, True),
    'hrp2_stand_box20.xml': (True, False),
    'hrp2_stand_box20_sensors.xml': (True, True),
}

if __name__ == '__main__':
    if len(sys.argv) != 3:
        raise SystemExit(__doc__.splitlines()[2])
    urdf, out_dir = os.path.abspath(sys.argv[1]), sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name, (box, sensors) in MODELS.items():
            out = os.path.join(out_dir, name)
            t = build(urdf, out_dir, tmp, box, sensors)
            ET.indent(t)
            t.write(out)
            m = mujoco.MjModel.from_xml_path(out)
            print(json.dumps({'model': name, 'nq': m.nq, 'nv': m.nv, 'nu': m.nu, 'nbody': m.nbody,
                              'ngeom': m.ngeom, 'nsensordata': m.nsensordata,
                              'mass_kg': round(float(sum(m.body_mass)), 3)}))
