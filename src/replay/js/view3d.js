// view3d.js: the 3-D view (three.js): floor, robot links, object boxes, hand-force arrows, ZMP,
// CoM, support polygon and footsteps, posed from the recorded frames. World frame: z up, x
// towards the object.
"use strict";
HaulReplay.view = (function (NS, THREE) {
  const raw = NS.raw;
  const scene3 = raw.scene || null;
  const V = {};
  let renderer, camera, controls, scene;
  const links = [];       // {group, name}
  const objectBoxes = [];
  let objectGroup = null;
  const arrows = [];      // [left measured, left target, right measured, right target]
  const footsteps = [];   // {loop, fill, planned ms, landed ms or null}
  let zmpDot, zmpRef, comDot, comLine, supportLine, supportFill;
  let follow = true, lastWaist = null, dirty = true;
  const FORCE_M_PER_N = 0.008, FORCE_MAX_M = 0.9;

  function linkColor(name) {
    if (/LEG_LINK5$/.test(name)) return 0x2b2f36;
    if (/ARM_LINK[56]$/.test(name)) return 0x474d57;
    if (/^(BODY|CHEST_LINK1|HEAD_LINK1)$/.test(name)) return 0xe9ecf0;
    if (/LINK[23]$/.test(name)) return 0x3569b8;
    return 0x6b7380;
  }

  function setPose(obj, xyzMm, quat) {
    obj.position.set(xyzMm[0] / 1000, xyzMm[1] / 1000, xyzMm[2] / 1000);
    obj.quaternion.set(quat[0] / 1e4, quat[1] / 1e4, quat[2] / 1e4, quat[3] / 1e4).normalize();
  }

  function shapeMesh(s, material) {
    let geo;
    if (s.type === "box") {
      geo = new THREE.BoxGeometry(s.size_mm[0] / 1000, s.size_mm[1] / 1000, s.size_mm[2] / 1000);
    } else if (s.type === "cylinder") {
      geo = new THREE.CylinderGeometry(s.radius_mm / 1000, s.radius_mm / 1000, s.length_mm / 1000, 24);
      geo.rotateX(Math.PI / 2); // URDF cylinders run along z, three's along y
    } else if (s.type === "sphere") {
      geo = new THREE.SphereGeometry(s.radius_mm / 1000, 20, 14);
    } else {
      return null;
    }
    const m = new THREE.Mesh(geo, material);
    setPose(m, s.xyz_mm || [0, 0, 0], s.quat || [0, 0, 0, 10000]);
    m.castShadow = true;
    m.receiveShadow = true;
    return m;
  }

  function disk(radius, color) {
    const g = new THREE.CylinderGeometry(radius, radius, 0.004, 28);
    g.rotateX(Math.PI / 2);
    return new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: color }));
  }

  function flatLoop(color, maxPts) {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(3 * maxPts), 3));
    g.setDrawRange(0, 0);
    return new THREE.LineLoop(g, new THREE.LineBasicMaterial({ color: color }));
  }

  function buildRobot() {
    for (const l of scene3.links || []) {
      const g = new THREE.Group();
      const mat = new THREE.MeshStandardMaterial({ color: linkColor(l.name), roughness: 0.55, metalness: 0.15 });
      for (const s of l.shapes || []) {
        const m = shapeMesh(s, mat);
        if (m) g.add(m);
      }
      scene.add(g);
      links.push({ group: g, name: l.name });
    }
  }

  function buildObject() {
    const o = scene3.object;
    if (!o || !Array.isArray(o.boxes)) return;
    objectGroup = new THREE.Group();
    const mat = new THREE.MeshStandardMaterial({ color: 0xc98a4b, roughness: 0.8, metalness: 0.0 });
    const edge = new THREE.LineBasicMaterial({ color: 0x5a3a18 });
    for (const b of o.boxes) {
      const m = shapeMesh({ type: "box", size_mm: b.size_mm, xyz_mm: b.center_mm, quat: [0, 0, 0, 10000] }, mat);
      if (!m) continue;
      m.add(new THREE.LineSegments(new THREE.EdgesGeometry(m.geometry), edge));
      objectGroup.add(m);
      objectBoxes.push(m);
    }
    scene.add(objectGroup);
  }

  function buildMarkers() {
    const colors = [0xe8443a, 0x2fb86b, 0xe8443a, 0x2fb86b];
    for (const c of colors) {
      const a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, c, 0.05, 0.03);
      a.visible = false;
      scene.add(a);
      arrows.push(a);
    }
    zmpDot = disk(0.022, 0xe8443a);
    zmpRef = new THREE.Mesh(new THREE.RingGeometry(0.024, 0.034, 32),
      new THREE.MeshBasicMaterial({ color: 0xe8443a, side: THREE.DoubleSide }));
    comDot = disk(0.02, 0x3b7dd8);
    const lg = new THREE.BufferGeometry();
    lg.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(6), 3));
    comLine = new THREE.Line(lg, new THREE.LineBasicMaterial({ color: 0x3b7dd8 }));
    supportLine = flatLoop(0x20a060, 64);
    const fg = new THREE.BufferGeometry();
    fg.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(3 * 3 * 64), 3));
    fg.setDrawRange(0, 0);
    supportFill = new THREE.Mesh(fg, new THREE.MeshBasicMaterial({
      color: 0x20a060, transparent: true, opacity: 0.22, side: THREE.DoubleSide, depthWrite: false,
    }));
    // The ground projections show through the feet: drawn last, without the depth test.
    [supportFill, supportLine, zmpRef, zmpDot, comDot].forEach(function (o, k) {
      o.material.depthTest = false;
      o.renderOrder = 10 + k;
    });
    for (const o of [zmpDot, zmpRef, comDot, comLine, supportLine, supportFill]) scene.add(o);
    // Footsteps: shown from when their walk was planned, faint until the foot lands.
    for (const f of raw.footsteps || []) {
      if (!Array.isArray(f.xyz_mm)) continue;
      const color = f.side === "left" ? 0x7b4fc9 : 0xd07a1f;
      const size = f.size_mm || [230, 131];
      const loop = flatLoop(color, 4);
      loop.material.transparent = true;
      const w = size[0] / 2000, h = size[1] / 2000;
      const p = loop.geometry.attributes.position;
      [[-w, -h], [w, -h], [w, h], [-w, h]].forEach(function (c, i) { p.setXYZ(i, c[0], c[1], 0.003); });
      loop.geometry.setDrawRange(0, 4);
      const fill = new THREE.Mesh(new THREE.PlaneGeometry(2 * w, 2 * h),
        new THREE.MeshBasicMaterial({ color: color, transparent: true, opacity: 0.18, depthWrite: false }));
      fill.position.z = 0.0025;
      loop.add(fill);
      setPose(loop, [f.xyz_mm[0], f.xyz_mm[1], 0], f.quat || [0, 0, 0, 10000]);
      scene.add(loop);
      footsteps.push({
        loop: loop, fill: fill,
        planned: typeof f.planned_s === "number" ? Math.round(f.planned_s * 1000) : 0,
        landed: typeof f.t_s === "number" ? Math.round(f.t_s * 1000) : null,
      });
    }
  }

  function placeFootsteps(ms) {
    for (const s of footsteps) {
      s.loop.visible = ms >= s.planned;
      const down = s.landed !== null && ms >= s.landed;
      s.loop.material.opacity = down ? 1 : 0.4;
      s.fill.visible = down;
    }
  }

  V.init = function (container) {
    scene = new THREE.Scene();
    scene.background = new THREE.Color(0xdfe6ee);
    camera = new THREE.PerspectiveCamera(40, 1, 0.02, 100);
    camera.up.set(0, 0, 1);
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.shadowMap.enabled = true;
    renderer.shadowMap.type = THREE.PCFSoftShadowMap;
    container.appendChild(renderer.domElement);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.3));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(1.2, -1.6, 5);
    sun.castShadow = true;
    sun.shadow.mapSize.set(2048, 2048);
    const sc = sun.shadow.camera;
    sc.left = -3; sc.right = 3; sc.top = 3; sc.bottom = -3; sc.near = 0.5; sc.far = 15;
    scene.add(sun);
    scene.add(sun.target);
    V.sun = sun;
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40),
      new THREE.MeshStandardMaterial({ color: 0xf3f4f6, roughness: 0.95 }));
    floor.receiveShadow = true;
    scene.add(floor);
    const grid = new THREE.GridHelper(12, 24, 0x9aa3ae, 0xc4cad2);
    grid.rotateX(Math.PI / 2);
    grid.position.z = 0.001;
    scene.add(grid);
    if (scene3) {
      buildRobot();
      buildObject();
      buildMarkers();
    }
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.enableDamping = false;
    controls.addEventListener("change", function () { dirty = true; });
    V.resetCamera();
    V.resize(container);
  };

  // Bounds [min, max] (x, y, z, m) of the robot's link origins and the object's boxes at the
  // first frame.
  function firstBounds() {
    const lo = [Infinity, Infinity, 0], hi = [-Infinity, -Infinity, 1.5];
    const grow = function (p, r) {
      for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k] - r[k]); hi[k] = Math.max(hi[k], p[k] + r[k]); }
    };
    for (let i = 0; i < links.length; i++) {
      grow([NS.get("links", 0, 7 * i) / 1000, NS.get("links", 0, 7 * i + 1) / 1000, NS.get("links", 0, 7 * i + 2) / 1000], [0.1, 0.1, 0.1]);
    }
    const o = scene3 && scene3.object;
    if (o && Array.isArray(o.boxes)) {
      const op = [NS.get("object", 0, 0) / 1000, NS.get("object", 0, 1) / 1000, NS.get("object", 0, 2) / 1000];
      for (const b of o.boxes) {
        grow([op[0] + b.center_mm[0] / 1000, op[1] + b.center_mm[1] / 1000, op[2] + b.center_mm[2] / 1000],
          [b.size_mm[0] / 2000, b.size_mm[1] / 2000, b.size_mm[2] / 2000]);
      }
    }
    if (!isFinite(lo[0])) { lo[0] = -0.5; lo[1] = -0.5; hi[0] = 0.5; hi[1] = 0.5; }
    return [lo, hi];
  }

  // Frames the robot and the object, seen from the robot's right, a little in front and above.
  V.resetCamera = function () {
    const b = firstBounds(), lo = b[0], hi = b[1];
    const size = Math.max(hi[0] - lo[0], hi[2] - lo[2], 1.2);
    const target = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.45 * hi[2]);
    const dir = new THREE.Vector3(0.42, -1, 0.3).normalize();
    camera.position.copy(target).addScaledVector(dir, 2.0 * size);
    controls.target.copy(target);
    controls.update();
    lastWaist = waist(0) || new THREE.Vector3();
  };

  V.setFollow = function (on) { follow = on; };

  V.resize = function (container) {
    dirty = true;
    const w = Math.max(container.clientWidth, 10), h = Math.max(container.clientHeight, 10);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };

  function waist(f) {
    if (!links.length || !NS.frames.count) return null;
    return new THREE.Vector3(NS.get("links", f, 0) / 1000, NS.get("links", f, 1) / 1000, NS.get("links", f, 2) / 1000);
  }

  function placeArrow(a, origin, f) {
    const len = Math.hypot(f.x, f.y, f.z) * FORCE_M_PER_N;
    a.visible = len > 0.004;
    if (!a.visible) return;
    a.position.copy(origin);
    a.setDirection(f.clone().normalize());
    const l = Math.min(len, FORCE_MAX_M);
    a.setLength(l, Math.min(0.05, 0.35 * l), Math.min(0.03, 0.2 * l));
  }

  // Poses everything at frame `f`.
  V.setFrame = function (f) {
    if (!scene3 || !NS.frames.count) return;
    const g = function (name, c) { return NS.get(name, f, c); };
    links.forEach(function (l, i) {
      const b = 7 * i;
      setPose(l.group, [g("links", b), g("links", b + 1), g("links", b + 2)],
        [g("links", b + 3), g("links", b + 4), g("links", b + 5), g("links", b + 6)]);
    });
    if (objectGroup) {
      setPose(objectGroup, [g("object", 0), g("object", 1), g("object", 2)],
        [g("object", 3), g("object", 4), g("object", 5), g("object", 6)]);
    }
    for (let side = 0; side < 2; side++) {
      const b = 9 * side;
      const o = new THREE.Vector3(g("hands", b) / 1000, g("hands", b + 1) / 1000, g("hands", b + 2) / 1000);
      // Forces on the hand from the object; drawn as the force the hand applies (towards the object).
      const m = new THREE.Vector3(g("hands", b + 3), g("hands", b + 4), g("hands", b + 5)).multiplyScalar(-0.1);
      const t = new THREE.Vector3(g("hands", b + 6), g("hands", b + 7), g("hands", b + 8)).multiplyScalar(-0.1);
      placeArrow(arrows[2 * side], o, m);
      placeArrow(arrows[2 * side + 1], o, t);
    }
    zmpDot.visible = g("balance", 2) > 0;
    zmpDot.position.set(g("balance", 0) / 1000, g("balance", 1) / 1000, 0.004);
    zmpRef.position.set(g("balance", 3) / 1000, g("balance", 4) / 1000, 0.005);
    const cx = g("balance", 5) / 1000, cy = g("balance", 6) / 1000, cz = g("balance", 7) / 1000;
    comDot.position.set(cx, cy, 0.003);
    const lp = comLine.geometry.attributes.position;
    lp.setXYZ(0, cx, cy, 0.003); lp.setXYZ(1, cx, cy, cz);
    lp.needsUpdate = true;
    comLine.geometry.computeBoundingSphere();
    placeFootsteps(NS.frameTimesMs[f] || 0);
    const poly = NS.supportAt(f);
    const sp = supportLine.geometry.attributes.position;
    const n = Math.min(poly.length / 2, 64);
    for (let i = 0; i < n; i++) sp.setXYZ(i, poly[2 * i] / 1000, poly[2 * i + 1] / 1000, 0.002);
    sp.needsUpdate = true;
    supportLine.geometry.setDrawRange(0, n);
    supportLine.geometry.computeBoundingSphere();
    // The hull is convex: a triangle fan from its first vertex fills it.
    const fp = supportFill.geometry.attributes.position;
    let k = 0;
    for (let i = 1; i + 1 < n; i++) {
      for (const j of [0, i, i + 1]) fp.setXYZ(k++, poly[2 * j] / 1000, poly[2 * j + 1] / 1000, 0.002);
    }
    fp.needsUpdate = true;
    supportFill.geometry.setDrawRange(0, k);
    supportFill.geometry.computeBoundingSphere();
    const w = waist(f);
    if (follow && w && lastWaist) {
      const d = w.clone().sub(lastWaist);
      d.z = 0;
      camera.position.add(d);
      controls.target.add(d);
      controls.update();
    }
    if (w) {
      lastWaist = w;
      V.sun.position.set(w.x + 1.2, w.y - 1.6, 5);
      V.sun.target.position.set(w.x, w.y, 0);
    }
  };

  // Renders now; software WebGL makes a frame costly, so the page renders only on a change.
  V.render = function () {
    if (renderer) renderer.render(scene, camera);
    dirty = false;
  };
  V.dirty = function () { return dirty; };

  V.counts = function () {
    let meshes = 0;
    for (const l of links) meshes += l.group.children.length;
    return {
      robotLinks: links.length, robotMeshes: meshes, objectBoxes: objectBoxes.length,
      forceArrows: arrows.length, footsteps: footsteps.length,
      footstepsShown: footsteps.filter(function (s) { return s.loop.visible; }).length,
    };
  };

  // Share of distinct colours in a grid of sampled pixels of the last render (0: blank).
  V.pixelStats = function () {
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const seen = new Set();
    for (let y = 0; y < h; y += 7) for (let x = 0; x < w; x += 7) {
      const i = 4 * (y * w + x);
      seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
    }
    return { width: w, height: h, distinctColors: seen.size };
  };
  V.camera = function () { return camera; };
  V.controls = function () { return controls; };
  return V;
})(HaulReplay, THREE);
