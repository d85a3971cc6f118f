// foothold's HTML viewer: draws a point cloud and a foothold map with three.js (classic build,
// global THREE, with THREE.OrbitControls). WriteHtmlView (src/view/html_view.cpp) inlines this
// file into a self-contained page together with three.js and two data blocks:
//   <script type="application/json" id="foothold-map">   the map JSON (html_view.h)
//   <script type="application/json" id="foothold-cloud">  {"count", "total", "stride",
//       "points": base64 of count x 3 little-endian float32 (m, the cloud's frame),
//       "sensor": [x, y, z] or null}
// The page sets document.title to "ok" once it has drawn, or to "error: ..." on any error, so
// that a headless browser can tell (tests/view/html_view_test.cpp). "#select=N" at the end of
// the address opens the panel of patch N.
(function () {
  'use strict';

  const PATCH_RGB = 0xd42a1e;     // patches: red
  const SELECTED_RGB = 0xff8c1a;  // the clicked patch: orange
  const SOLE_RGB = 0x22aa3a;      // contact soles: green
  const LEFT_RGB = 0x2f6fdf;      // a plan's left-foot soles: blue
  const RIGHT_RGB = 0xf08c1e;     // a plan's right-foot soles: orange
  const POINT_RGB = 0xffd400;     // contact points: yellow
  // Height colours (a cividis-like ramp, dark blue to yellow: never red or green).
  const RAMP = [[0, 34, 78], [61, 77, 110], [124, 123, 120], [188, 175, 111], [254, 232, 56]];

  function fail(message) {
    document.title = 'error: ' + message;
    const box = document.getElementById('foothold-error');
    if (box) {
      box.textContent = 'Viewer error: ' + message;
      box.style.display = 'block';
    }
  }
  window.addEventListener('error', function (event) {
    fail(event.message || String(event.error));
  });

  function readJson(id) {
    return JSON.parse(document.getElementById(id).textContent);
  }

  function isNumberArray(a, minLength) {
    return Array.isArray(a) && a.length >= minLength &&
        a.every(function (x) { return typeof x === 'number' && isFinite(x); });
  }

  function decodeFloats(base64) {
    const binary = atob(base64);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return new Float32Array(bytes.buffer, 0, Math.floor(bytes.length / 4));
  }

  function rampColor(s, out) {
    const x = Math.min(1, Math.max(0, s)) * (RAMP.length - 1);
    const i = Math.min(RAMP.length - 2, Math.floor(x));
    const f = x - i;
    for (let c = 0; c < 3; ++c) out[c] = (RAMP[i][c] + f * (RAMP[i + 1][c] - RAMP[i][c])) / 255;
    return out;
  }

  // The pose {r, t}: r a rotation vector (rad, exponential map), t (m).
  function poseMatrix(r, t) {
    const q = new THREE.Quaternion();
    const angle = Math.hypot(r[0], r[1], r[2]);
    if (angle > 1e-12) {
      q.setFromAxisAngle(new THREE.Vector3(r[0] / angle, r[1] / angle, r[2] / angle), angle);
    }
    return new THREE.Matrix4().compose(new THREE.Vector3(t[0], t[1], t[2]), q,
                                       new THREE.Vector3(1, 1, 1));
  }

  // Local height zl(u) of a patch (include/foothold/patch/patch.h).
  function heightFunction(surface, k) {
    const k0 = k.length > 0 ? k[0] : 0;
    const k1 = k.length > 1 ? k[1] : k0;
    switch (surface) {
      case 'plane':
        return function () { return 0; };
      case 'sphere':
        return function (x, y) {
          if (k0 === 0) return 0;
          return (1 - Math.sqrt(Math.max(0, 1 - k0 * k0 * (x * x + y * y)))) / k0;
        };
      case 'cylinder': {
        const kc = k.length > 1 ? k[1] : k0;  // [k], or the internal (0, k)
        return function (x, y) {
          if (kc === 0) return 0;
          return (1 - Math.sqrt(Math.max(0, 1 - kc * kc * y * y))) / kc;
        };
      }
      case 'elliptic_paraboloid':
      case 'hyperbolic_paraboloid':
      case 'cylindric_paraboloid':
      case 'circular_paraboloid':
        return function (x, y) { return 0.5 * (k0 * x * x + k1 * y * y); };
      default:
        return null;
    }
  }

  // The boundary curve in the patch's local xy plane, counter-clockwise (patch/boundary.h).
  function boundaryPerimeter(boundary, d, n) {
    const points = [];
    if (boundary === 'circle' || boundary === 'ellipse') {
      const dx = d[0], dy = boundary === 'circle' ? d[0] : d[1];
      if (!(dx > 0 && dy > 0)) return null;
      for (let i = 0; i < n; ++i) {
        const a = 2 * Math.PI * i / n;
        points.push([dx * Math.cos(a), dy * Math.sin(a)]);
      }
      return points;
    }
    let vertices;
    if (boundary === 'rectangle') {
      if (!(d[0] > 0 && d[1] > 0)) return null;
      vertices = [[d[0], d[1]], [-d[0], d[1]], [-d[0], -d[1]], [d[0], -d[1]]];
    } else if (boundary === 'quad') {
      const g = d[4];
      if (!(d.slice(0, 4).every(function (x) { return x > 0; }) && g > 0 && g < Math.PI / 2)) {
        return null;
      }
      const angles = [g, Math.PI - g, Math.PI + g, -g];
      vertices = angles.map(function (a, i) { return [d[i] * Math.cos(a), d[i] * Math.sin(a)]; });
    } else {
      return null;
    }
    const perEdge = Math.max(1, Math.ceil(n / 4));
    for (let e = 0; e < 4; ++e) {
      const a = vertices[e], b = vertices[(e + 1) % 4];
      for (let s = 0; s < perEdge; ++s) {
        const f = s / perEdge;
        points.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]);
      }
    }
    return points;
  }

  // A triangle mesh of a patch in W: rings scaled from the apex to the boundary (every boundary
  // is convex and contains the apex). Null when the parameters are missing or invalid.
  function patchGeometry(patch, lift) {
    if (typeof patch.surface !== 'string' || typeof patch.boundary !== 'string' ||
        !isNumberArray(patch.d, 1) || !isNumberArray(patch.r, 3) || !isNumberArray(patch.t, 3)) {
      return null;
    }
    const k = isNumberArray(patch.k, 1) ? patch.k : [0, 0];
    const zl = heightFunction(patch.surface, k);
    const perimeter = boundaryPerimeter(patch.boundary, patch.d, 64);
    if (!zl || !perimeter) return null;
    const rings = 12;
    const n = perimeter.length;
    const local = [[0, 0]];
    for (let j = 1; j <= rings; ++j) {
      for (let i = 0; i < n; ++i) local.push([perimeter[i][0] * j / rings, perimeter[i][1] * j / rings]);
    }
    const positions = new Float32Array(local.length * 3);
    local.forEach(function (u, i) {
      positions[3 * i] = u[0];
      positions[3 * i + 1] = u[1];
      positions[3 * i + 2] = zl(u[0], u[1]);
    });
    const index = [];
    const at = function (j, i) { return j === 0 ? 0 : 1 + (j - 1) * n + (i % n); };
    for (let i = 0; i < n; ++i) index.push(0, at(1, i), at(1, i + 1));
    for (let j = 1; j < rings; ++j) {
      for (let i = 0; i < n; ++i) {
        index.push(at(j, i), at(j + 1, i), at(j + 1, i + 1));
        index.push(at(j, i), at(j + 1, i + 1), at(j, i + 1));
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setIndex(index);
    geometry.computeVertexNormals();
    // Lift the surface along its normals (+z side, toward the sensor) so that the noisy points
    // under it do not show through.
    const normals = geometry.getAttribute('normal').array;
    for (let i = 0; i < local.length; ++i) {
      for (let c = 0; c < 3; ++c) positions[3 * i + c] += lift * normals[3 * i + c];
    }
    geometry.applyMatrix4(poseMatrix(patch.r, patch.t));
    geometry.computeVertexNormals();
    const outline = [];
    for (let i = 0; i < n; ++i) outline.push(1 + (rings - 1) * n + i);
    return {geometry: geometry, outline: outline};
  }

  // "rect:LxW" (a sole L m long and W m wide) or "sphere:R" (radius R m).
  function parseFoot(spec) {
    if (typeof spec !== 'string') return null;
    let m = /^rect:([0-9.eE+-]+)x([0-9.eE+-]+)$/.exec(spec.trim());
    if (m && +m[1] > 0 && +m[2] > 0) return {type: 'rect', hx: +m[1] / 2, hy: +m[2] / 2};
    m = /^sphere:([0-9.eE+-]+)$/.exec(spec.trim());
    if (m && +m[1] > 0) return {type: 'sphere', radius: +m[1]};
    return null;
  }

  // The sole in the contact pose's frame S: a rectangle in S's xy plane, or a sphere whose lowest
  // point (along -z_S) is S's origin.
  function soleObject(foot, pose, lift, color) {
    const X = poseMatrix(pose.r, pose.t);
    const material = new THREE.MeshBasicMaterial({
      color: color, side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -4});
    const group = new THREE.Group();
    if (foot.type === 'sphere') {
      const sphere = new THREE.Mesh(new THREE.SphereGeometry(foot.radius, 32, 16),
                                    new THREE.MeshLambertMaterial({color: color}));
      sphere.position.set(0, 0, foot.radius + lift);
      group.add(sphere);
    } else {
      const corners = [[foot.hx, foot.hy], [-foot.hx, foot.hy], [-foot.hx, -foot.hy],
                       [foot.hx, -foot.hy]];
      const positions = new Float32Array(12);
      corners.forEach(function (c, i) { positions.set([c[0], c[1], lift], 3 * i); });
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
      geometry.setIndex([0, 1, 2, 0, 2, 3]);
      group.add(new THREE.Mesh(geometry, material));
      const edge = new THREE.BufferGeometry();
      edge.setAttribute('position', new THREE.BufferAttribute(positions, 3));
      group.add(new THREE.LineLoop(edge, new THREE.LineBasicMaterial({color: 0x0b5a19})));
      // The sole's forward direction (+x_S).
      const arrow = new THREE.BufferGeometry().setFromPoints(
          [new THREE.Vector3(0, 0, lift), new THREE.Vector3(foot.hx, 0, lift)]);
      group.add(new THREE.Line(arrow, new THREE.LineBasicMaterial({color: 0x0b5a19})));
    }
    group.applyMatrix4(X);
    return group;
  }

  // A plan step's number: a text sprite of constant screen size above the sole.
  function stepLabel(text, pose, lift, color) {
    const canvas = document.createElement('canvas');
    canvas.width = 64;
    canvas.height = 64;
    const g = canvas.getContext('2d');
    g.fillStyle = '#' + color.toString(16).padStart(6, '0');
    g.beginPath();
    g.arc(32, 32, 30, 0, 2 * Math.PI);
    g.fill();
    g.fillStyle = '#ffffff';
    g.font = 'bold 34px sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(text, 32, 34);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial(
        {map: new THREE.CanvasTexture(canvas), depthTest: false, sizeAttenuation: false}));
    sprite.scale.set(0.04, 0.04, 1);
    const X = poseMatrix(pose.r, pose.t);
    sprite.position.set(0, 0, 6 * lift).applyMatrix4(X);
    return sprite;
  }

  function formatNumber(x) {
    if (Number.isInteger(x)) return String(x);
    return String(Number(x.toPrecision(4)));
  }

  function formatValue(key, v) {
    if (typeof v === 'number') {
      return /yaw/i.test(key) ? formatNumber(v) + ' rad (' + formatNumber(v * 180 / Math.PI) + '\u00b0)'
                              : formatNumber(v);
    }
    if (Array.isArray(v)) {
      if (v.length > 12) return '(' + v.length + ' items)';
      if (/yaw/i.test(key) && v.every(function (x) { return isNumberArray(x, 2); })) {
        return v.map(function (iv) {
          return '[' + formatNumber(iv[0] * 180 / Math.PI) + '\u00b0, ' +
                 formatNumber(iv[1] * 180 / Math.PI) + '\u00b0]';
        }).join(' ') || '(none)';
      }
      return '[' + v.map(function (x) { return formatValue('', x); }).join(', ') + ']';
    }
    if (v !== null && typeof v === 'object') {
      return Object.keys(v).map(function (k) { return k + ': ' + formatValue(k, v[k]); }).join('; ');
    }
    return String(v);
  }

  function showPanel(index, patch) {
    const panel = document.getElementById('foothold-panel');
    const table = document.getElementById('foothold-panel-table');
    document.getElementById('foothold-panel-title').textContent = 'Patch ' + index;
    table.textContent = '';
    // The shape first, the contact last, everything else in between.
    const first = ['score', 'surface', 'boundary', 'k', 'd', 'r', 't'];
    const keys = first.filter(function (k) { return k in patch; }).concat(
        Object.keys(patch).filter(function (k) { return first.indexOf(k) < 0 && k !== 'contact'; }),
        'contact' in patch ? ['contact'] : []);
    const addRow = function (key, v) {
      const row = document.createElement('tr');
      const name = document.createElement('th');
      const value = document.createElement('td');
      name.textContent = key;
      value.textContent = formatValue(key, v);
      row.appendChild(name);
      row.appendChild(value);
      table.appendChild(row);
    };
    // The contact's headline numbers first (foothold run's map: docs/pipeline.md).
    const contact = patch.contact !== null && typeof patch.contact === 'object' ? patch.contact : {};
    [['contact type', contact.type], ['stable', contact.stable],
     ['positive residual (m)', contact.positive_residual]].forEach(function (row) {
      if (row[1] !== undefined && row[1] !== null) addRow(row[0], row[1]);
    });
    keys.forEach(function (key) { addRow(key, patch[key]); });
    panel.style.display = 'block';
  }

  function main() {
    const map = readJson('foothold-map');
    const cloud = readJson('foothold-cloud');
    const patches = Array.isArray(map.patches) ? map.patches : [];
    const up = new THREE.Vector3(0, 0, 1);
    if (isNumberArray(map.up, 3) && Math.hypot(map.up[0], map.up[1], map.up[2]) > 0) {
      up.set(map.up[0], map.up[1], map.up[2]).normalize();
    }
    const foot = parseFoot(map.foot);

    const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(window.innerWidth, window.innerHeight);
    document.body.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf3f3ef);
    const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.01, 1000);
    camera.up.copy(up);
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const light = new THREE.DirectionalLight(0xffffff, 0.6);
    camera.add(light);
    light.position.set(0.3, 1, 0.5);
    scene.add(camera);

    // The cloud, coloured by height along `up` between its 2nd and 98th percentiles.
    const xyz = decodeFloats(cloud.points || '');
    const count = Math.floor(xyz.length / 3);
    const bounds = new THREE.Box3();
    const point = new THREE.Vector3();
    if (count > 0) {
      const heights = new Float32Array(count);
      for (let i = 0; i < count; ++i) {
        point.set(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        heights[i] = point.dot(up);
        bounds.expandByPoint(point);
      }
      const sorted = Float32Array.from(heights).sort();
      const lo = sorted[Math.floor(0.02 * (count - 1))];
      const hi = sorted[Math.floor(0.98 * (count - 1))];
      const colors = new Float32Array(3 * count);
      const rgb = [0, 0, 0];
      for (let i = 0; i < count; ++i) {
        colors.set(rampColor(hi > lo ? (heights[i] - lo) / (hi - lo) : 0.5, rgb), 3 * i);
      }
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(xyz.subarray(0, 3 * count), 3));
      geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
      scene.add(new THREE.Points(geometry, new THREE.PointsMaterial(
          {size: 2, sizeAttenuation: false, vertexColors: true})));
    }

    // Patches, soles and contact points. Patches are drawn lifted by 0.8% of the cloud's size
    // along their normals, soles 1.5 times as much, so that the points do not hide them.
    const sceneSize = bounds.isEmpty() ? 1 : bounds.getSize(new THREE.Vector3()).length();
    const lift = 0.008 * sceneSize;
    const meshes = [];
    let skipped = 0, contacts = 0;
    patches.forEach(function (patch, index) {
      if (patch === null || typeof patch !== 'object') { ++skipped; return; }
      const built = patchGeometry(patch, lift);
      if (!built) {
        ++skipped;
      } else {
        const mesh = new THREE.Mesh(built.geometry, new THREE.MeshLambertMaterial(
            {color: PATCH_RGB, side: THREE.DoubleSide}));
        mesh.userData = {index: index, patch: patch};
        scene.add(mesh);
        meshes.push(mesh);
        const outline = new THREE.BufferGeometry();
        outline.setAttribute('position', built.geometry.getAttribute('position'));
        outline.setIndex(built.outline);
        scene.add(new THREE.LineLoop(outline, new THREE.LineBasicMaterial({color: 0x6e0d07})));
        built.geometry.computeBoundingBox();
        bounds.union(built.geometry.boundingBox);
      }
      const contact = patch.contact;
      if (contact && typeof contact === 'object') {
        ++contacts;
        const pose = contact.pose;
        if (foot && pose && isNumberArray(pose.r, 3) && isNumberArray(pose.t, 3)) {
          // A plan's steps carry their foot ("side") and number ("step").
          const color = patch.side === 'left' ? LEFT_RGB : patch.side === 'right' ? RIGHT_RGB
                                                                                    : SOLE_RGB;
          scene.add(soleObject(foot, pose, 1.5 * lift, color));
          if (Number.isInteger(patch.step)) {
            scene.add(stepLabel(String(patch.step), pose, lift, color));
          }
        }
        if (Array.isArray(contact.points_world)) {
          const pts = contact.points_world.filter(function (p) { return isNumberArray(p, 3); });
          if (pts.length > 0) {
            const geometry = new THREE.BufferGeometry().setFromPoints(
                pts.map(function (p) { return new THREE.Vector3(p[0], p[1], p[2]); }));
            scene.add(new THREE.Points(geometry, new THREE.PointsMaterial(
                {color: POINT_RGB, size: 7, sizeAttenuation: false, depthTest: false})));
          }
        }
      }
    });

    // Frame everything from above and behind the sensor, 40 degrees up, 25 degrees to the side.
    if (bounds.isEmpty()) bounds.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    const center = bounds.getCenter(new THREE.Vector3());
    const radius = Math.max(1e-3, 0.5 * bounds.getSize(new THREE.Vector3()).length());
    let back = new THREE.Vector3(1, 0, 0);
    if (isNumberArray(cloud.sensor, 3)) {
      back.set(cloud.sensor[0], cloud.sensor[1], cloud.sensor[2]).sub(center);
    }
    back.addScaledVector(up, -back.dot(up));
    if (back.lengthSq() < 1e-12) {
      back.set(1, 0, 0).addScaledVector(up, -up.x);
      if (back.lengthSq() < 1e-12) back.set(0, 1, 0).addScaledVector(up, -up.y);
    }
    back.normalize().applyAxisAngle(up, 25 * Math.PI / 180);
    const elevation = 40 * Math.PI / 180;
    const direction = back.multiplyScalar(Math.cos(elevation)).addScaledVector(up, Math.sin(elevation));
    const distance = 0.8 * radius / Math.sin(0.5 * camera.fov * Math.PI / 180);
    camera.position.copy(center).addScaledVector(direction, distance);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(center);
    controls.update();

    const render = function () { renderer.render(scene, camera); };
    controls.addEventListener('change', render);
    window.addEventListener('resize', function () {
      camera.aspect = window.innerWidth / window.innerHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(window.innerWidth, window.innerHeight);
      render();
    });

    // Click (without dragging) on a patch: highlight it and show its numbers.
    const raycaster = new THREE.Raycaster();
    let down = null;
    renderer.domElement.addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
    renderer.domElement.addEventListener('pointerup', function (e) {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
      const rect = renderer.domElement.getBoundingClientRect();
      const ndc = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1,
                                    -((e.clientY - rect.top) / rect.height) * 2 + 1);
      raycaster.setFromCamera(ndc, camera);
      const hit = raycaster.intersectObjects(meshes, false)[0];
      meshes.forEach(function (m) { m.material.color.setHex(PATCH_RGB); });
      if (hit) {
        hit.object.material.color.setHex(SELECTED_RGB);
        showPanel(hit.object.userData.index, hit.object.userData.patch);
      } else {
        document.getElementById('foothold-panel').style.display = 'none';
      }
      render();
    });
    document.getElementById('foothold-panel-close').addEventListener('click', function () {
      document.getElementById('foothold-panel').style.display = 'none';
    });

    let info = count + ' points';
    if (cloud.total > count) info += ' (1 in ' + cloud.stride + ' of ' + cloud.total + ')';
    info += ', ' + meshes.length + ' patches';
    if (skipped > 0) info += ' (' + skipped + ' not drawn: missing or invalid parameters)';
    info += ', ' + contacts + ' contacts';
    if (typeof map.foot === 'string') info += ', foot ' + map.foot + (foot ? '' : ' (not understood)');
    document.getElementById('foothold-info').textContent = info;

    // "#select=N" in the address opens patch N's panel, as a click would.
    const selected = /(?:^#|&)select=(\d+)/.exec(window.location.hash);
    if (selected) {
      const mesh = meshes.find(function (m) { return m.userData.index === +selected[1]; });
      if (mesh) {
        mesh.material.color.setHex(SELECTED_RGB);
        showPanel(mesh.userData.index, mesh.userData.patch);
      }
    }

    render();
    if (!document.title.startsWith('error')) document.title = 'ok';
  }

  try {
    main();
  } catch (e) {
    fail(e && e.message ? e.message : String(e));
  }
})();
