// The eyehand viewer page: loads the scene once (/api/scene), then follows the state stream
// (/api/state) to move the robot, draw the LEDs and the fixation point over the camera
// streams, plot every joint and keep the sliders in step. Moving a slider commands the rig
// (/api/command). Everything the page knows is on window.eyehand, for a person at the
// console and for the browser test.
(function () {
  'use strict';

  const eyehand = (window.eyehand = {
    scene: null,        // /api/scene as loaded
    state: null,        // the newest state message
    states: 0,          // state messages received
    rendered: 0,        // 3-D frames drawn with a state applied
    commandsSent: 0,
    lastAnswer: null,   // the last answer of a POST
    timing: {},         // ms since the page began: scene, meshes, state, drawn
  });
  const mark = (what) => {
    if (!(what in eyehand.timing)) eyehand.timing[what] = Math.round(performance.now());
  };
  let resolveReady;
  // Resolves once the robot's meshes are in the scene and a frame was drawn at a state.
  eyehand.ready = new Promise((resolve) => (resolveReady = resolve));

  const PLOT_SECONDS = 10;
  const PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22'];
  const $ = (id) => document.getElementById(id);
  const el = (tag, props, parent) => {
    const e = Object.assign(document.createElement(tag), props || {});
    if (parent) parent.appendChild(e);
    return e;
  };

  function say(text) {
    $('message').textContent = text || '';
  }

  async function post(path, body) {
    const response = await fetch(path, {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify(body || {}),
    });
    const answer = await response.json();
    eyehand.lastAnswer = answer;
    say(answer.status === 'ok' ? '' : path + ': ' + answer.status + ': ' + answer.message);
    return answer;
  }

  // ---- 3-D scene ------------------------------------------------------------------------
  let renderer, camera, controls, world;
  const links = [];    // THREE.Group per link, model order
  const objects = [];  // THREE.Group per scene object, the scene's order
  let dirty = true;

  function material(visual, withVertexColors) {
    const color = new THREE.Color(visual.rgba[0], visual.rgba[1], visual.rgba[2]);
    const transparent = visual.rgba[3] < 1;
    if (visual.emissive) return new THREE.MeshBasicMaterial({ color, transparent, opacity: visual.rgba[3] });
    // Lambert (no specular highlight): a surface's colour is its own scaled by the light, as
    // the rig's renderer shades it.
    return new THREE.MeshLambertMaterial({
      color: withVertexColors ? 0xffffff : color,
      vertexColors: withVertexColors ? THREE.VertexColors : THREE.NoColors,
      transparent,
      opacity: visual.rgba[3],
      side: THREE.DoubleSide,
    });
  }

  async function meshGeometry(info) {
    const buffer = await (await fetch(info.url)).arrayBuffer();
    const n = info.vertices;
    let offset = 0;
    const floats = (count) => {
      const a = new Float32Array(buffer, offset, count);
      offset += count * 4;
      return a;
    };
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(floats(3 * n), 3));
    if (info.normals) g.setAttribute('normal', new THREE.BufferAttribute(floats(3 * n), 3));
    if (info.colors) {
      const rgba = floats(4 * n);
      const rgb = new Float32Array(3 * n);  // three.js r111 takes vertex colours as RGB
      for (let i = 0; i < n; ++i) for (let k = 0; k < 3; ++k) rgb[3 * i + k] = rgba[4 * i + k];
      g.setAttribute('color', new THREE.BufferAttribute(rgb, 3));
    }
    if (info.uvs) g.setAttribute('uv', new THREE.BufferAttribute(floats(2 * n), 2));
    g.setIndex(new THREE.BufferAttribute(new Uint32Array(buffer, offset, 3 * info.triangles), 1));
    if (!info.normals) g.computeVertexNormals();
    // Textured triangles draw with their image (material 1 + k), the rest with the
    // visual's colours (material 0): groups cover every triangle once, in index order.
    if (info.textures.length) {
      let next = 0;
      info.textures.forEach((t, k) => {
        if (t.first > next) g.addGroup(next, t.first - next, 0);
        g.addGroup(t.first, t.count, 1 + k);
        next = t.first + t.count;
      });
      if (next < 3 * info.triangles) g.addGroup(next, 3 * info.triangles - next, 0);
    }
    return g;
  }

  // A textured mesh's materials: `base` for its plain triangles, then one per image (the
  // image is the diffuse colour, as the rig's renderer draws it).
  const textureLoader = new THREE.TextureLoader();
  function meshMaterials(base, info) {
    if (!info.textures.length) return base;
    return [base].concat(info.textures.map((t) => new THREE.MeshLambertMaterial({
      map: textureLoader.load(t.url, () => (dirty = true)),
      side: THREE.DoubleSide,
    })));
  }

  function primitive(visual) {
    switch (visual.shape) {
      case 'box':
        return new THREE.BoxBufferGeometry(visual.size[0], visual.size[1], visual.size[2]);
      case 'sphere':
        return new THREE.SphereBufferGeometry(visual.radius, 32, 16);
      case 'cylinder':
        // URDF cylinders stand along z, three.js's along y.
        return new THREE.CylinderBufferGeometry(visual.radius, visual.radius, visual.length, 32).rotateX(Math.PI / 2);
    }
    throw new Error('unknown visual shape ' + visual.shape);
  }

  function setPose(object, p) {
    object.position.set(p[0], p[1], p[2]);
    object.quaternion.set(p[3], p[4], p[5], p[6]);
  }

  async function build3d(scene) {
    const canvas = $('scene');
    if (!scene.links.length && !scene.objects.length) {
      $('noscene').hidden = false;
      return;
    }
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
    renderer.setClearColor(0xececec);
    world = new THREE.Scene();
    const v = scene.view;
    camera = new THREE.PerspectiveCamera(v.fov_deg, canvas.clientWidth / canvas.clientHeight, 0.01, 200);
    camera.up.set(0, 0, 1);  // the world's z is up
    camera.position.set(v.eye[0], v.eye[1], v.eye[2]);
    world.add(camera);
    world.add(new THREE.AmbientLight(0xffffff, 0.45));
    const headlight = new THREE.DirectionalLight(0xffffff, 0.55);  // moves with the view
    headlight.position.set(0.3, 0.6, 1);
    camera.add(headlight);
    const grid = new THREE.GridHelper(10, 40, 0x999999, 0xcccccc);  // the floor, z = 0, 0.25 m squares
    grid.rotation.x = Math.PI / 2;
    world.add(grid);
    controls = new THREE.OrbitControls(camera, canvas);
    controls.target.set(v.target[0], v.target[1], v.target[2]);
    controls.addEventListener('change', () => (dirty = true));
    controls.update();
    eyehand.camera = camera;

    const geometries = await Promise.all(scene.meshes.map(meshGeometry));
    mark('meshes');
    const body = (named) => {
      const group = new THREE.Group();
      group.name = named.name;
      for (const visual of named.visuals) {
        const info = visual.shape === 'mesh' ? scene.meshes[visual.mesh] : null;
        const mesh = info
          ? new THREE.Mesh(geometries[visual.mesh], meshMaterials(material(visual, info.colors), info))
          : new THREE.Mesh(primitive(visual), material(visual, false));
        if (visual.shape === 'mesh') mesh.scale.set(visual.scale[0], visual.scale[1], visual.scale[2]);
        const holder = new THREE.Group();  // the visual's origin in the link, then the mesh's scale
        setPose(holder, visual.origin);
        holder.add(mesh);
        group.add(holder);
      }
      world.add(group);
      return group;
    };
    for (const link of scene.links) links.push(body(link));
    for (const object of scene.objects) {
      const group = body(object);
      setPose(group, object.pose);
      objects.push(group);
    }
    requestAnimationFrame(draw);
  }

  function draw() {
    if (dirty && renderer) {
      renderer.render(world, camera);
      dirty = false;
      if (eyehand.state && eyehand.state.links.length === links.length) {
        eyehand.rendered += 1;
        mark('drawn');
        resolveReady();
      }
    }
    requestAnimationFrame(draw);
  }

  // The 3-D view's drawing area in page pixels (inside the canvas's border).
  eyehand.sceneRect = function () {
    const c = $('scene');
    const r = c.getBoundingClientRect();
    return { x: r.left + c.clientLeft, y: r.top + c.clientTop, width: c.clientWidth, height: c.clientHeight };
  };

  // ---- cameras and what is drawn over them ------------------------------------------------
  const overlays = {};  // stream name -> {canvas, camera}

  function buildCameras(scene) {
    const box = $('cameras');
    for (const cam of scene.cameras) {
      const holder = el('div', { className: 'camera' }, box);
      el('div', { className: 'label', textContent: cam.label + ' (' + cam.width + ' x ' + cam.height + ')' }, holder);
      const frame = el('div', { className: 'frame' }, holder);
      const img = el('img', { src: cam.stream, alt: cam.label, width: cam.width, height: cam.height }, frame);
      img.dataset.camera = cam.name;
      const canvas = el('canvas', { width: cam.width, height: cam.height }, frame);
      overlays[cam.name] = { canvas, camera: cam };
    }
  }

  function cross(ctx, u, v, size, color) {
    ctx.strokeStyle = color;
    ctx.beginPath();
    ctx.moveTo(u - size, v); ctx.lineTo(u + size, v);
    ctx.moveTo(u, v - size); ctx.lineTo(u, v + size);
    ctx.stroke();
  }

  function ring(ctx, p, radius, color) {
    if (!p) return;
    ctx.strokeStyle = color;
    ctx.beginPath();
    ctx.arc(p[0] + 0.5, p[1] + 0.5, radius, 0, 2 * Math.PI);  // pixel (0, 0) is the top-left pixel's centre
    ctx.stroke();
  }

  function drawMarks(state) {
    for (const name of ['left', 'right']) {
      const o = overlays[name];
      if (!o) continue;
      const m = state.marks[name];
      const ctx = o.canvas.getContext('2d');
      const scale = o.camera.width / 320;  // lines of about the same width whatever the image size
      ctx.clearRect(0, 0, o.canvas.width, o.canvas.height);
      ctx.lineWidth = 1.5 * scale;
      cross(ctx, m.fixation[0] + 0.5, m.fixation[1] + 0.5, 10 * scale, '#ffff00');  // where a fixated point lies
      ring(ctx, m.red, 9 * scale, '#00ffff');   // the hand LED (red), in a colour that stands out from it
      ring(ctx, m.blue, 9 * scale, '#ffa500');  // the target LED (blue)
    }
  }

  // ---- joint groups: sliders and plots ----------------------------------------------------
  const groups = {};  // name -> {sliders, outputs, canvas, history, joints}

  function readout(joint, value) {
    if (value === null || value === undefined) return '—';
    const shown = joint.kind === 'prismatic' ? (value * 1000).toFixed(1) : ((value * 180) / Math.PI).toFixed(1);
    return (shown === '-0.0' ? '0.0' : shown) + (joint.kind === 'prismatic' ? ' mm' : '°');
  }

  // Limits that are infinite (a continuous joint) arrive as null: one turn either way.
  const lowerOf = (j) => (j.lower === null ? -Math.PI : j.lower);
  const upperOf = (j) => (j.upper === null ? Math.PI : j.upper);

  function buildGroups(scene) {
    const box = $('groups');
    const commanding = scene.mode === 'live';
    for (const g of scene.groups) {
      const holder = el('div', { className: 'group' }, box);
      el('h3', { textContent: g.name + (commanding ? '' : ' (measured)') }, holder);
      const entry = { sliders: [], outputs: [], joints: g.joints, history: [], inflight: {}, dragging: {} };
      g.joints.forEach((j, i) => {
        const row = el('div', { className: 'joint' }, holder);
        const label = el('label', { title: j.name }, row);
        el('span', { className: 'swatch', style: 'background:' + PALETTE[i % PALETTE.length] }, label);
        label.appendChild(document.createTextNode(j.name));
        const lo = lowerOf(j), hi = upperOf(j);
        const slider = el('input', { type: 'range', min: lo, max: hi, step: (hi - lo) / 1000, disabled: !commanding }, row);
        slider.dataset.group = g.name;
        slider.dataset.joint = j.name;
        const output = el('output', {}, row);
        slider.addEventListener('input', () => {
          entry.dragging[i] = true;
          output.textContent = readout(j, parseFloat(slider.value));
          send(g.name, j.name, slider, entry, i);
        });
        slider.addEventListener('change', () => (entry.dragging[i] = false));
        entry.sliders.push(slider);
        entry.outputs.push(output);
      });
      entry.canvas = el('canvas', { className: 'plot', width: 400, height: 110 }, holder);
      el('div', { textContent: 'solid: measured, dashed: commanded (last ' + PLOT_SECONDS + ' s)', style: 'font-size:11px;color:#666' }, holder);
      groups[g.name] = entry;
    }
  }

  // One request per joint in flight; the newest value follows when it returns, so a fast
  // drag sends as many commands as the rig can take and ends on the slider's last value.
  async function send(group, joint, slider, entry, i) {
    if (entry.inflight[i]) {
      entry.inflight[i] = 'again';
      return;
    }
    entry.inflight[i] = true;
    for (;;) {
      const value = parseFloat(slider.value);
      eyehand.commandsSent += 1;
      try {
        await post('/api/command', { group, joint, position: value });
      } catch (e) {
        say('/api/command: ' + e);
      }
      if (entry.inflight[i] !== 'again') break;
      entry.inflight[i] = true;
    }
    entry.inflight[i] = false;
  }

  function updateGroups(state) {
    for (const g of state.groups) {
      const entry = groups[g.name];
      if (!entry) continue;
      entry.history.push({ t: state.time, position: g.position, command: g.command || [] });
      while (entry.history.length && entry.history[0].t < state.time - PLOT_SECONDS) entry.history.shift();
      if (entry.history.length > 1 && entry.history[entry.history.length - 2].t > state.time) entry.history = [entry.history.pop()];
      entry.joints.forEach((j, i) => {
        const slider = entry.sliders[i];
        // A slider follows the rig unless the hand is on it: on a live rig its command,
        // else (a recording, a protocol's run) what the joint measures.
        if (!entry.dragging[i] && !entry.inflight[i]) {
          const live = eyehand.scene.mode === 'live' && g.goal && g.goal[i] !== null;
          const shown = live ? g.goal[i] : g.position[i];
          if (shown !== null) slider.value = shown;
        }
        entry.outputs[i].textContent = readout(j, g.position[i]);
      });
      plot(entry, state.time);
    }
  }

  function plot(entry, now) {
    const c = entry.canvas, ctx = c.getContext('2d');
    ctx.clearRect(0, 0, c.width, c.height);
    let lo = Infinity, hi = -Infinity;
    for (const s of entry.history) {
      for (const v of s.position.concat(s.command)) if (v !== null) (lo = Math.min(lo, v)), (hi = Math.max(hi, v));
    }
    if (!isFinite(lo)) return;
    if (hi - lo < 1e-3) (lo -= 0.05), (hi += 0.05);
    const pad = 0.08 * (hi - lo);
    lo -= pad; hi += pad;
    // The last PLOT_SECONDS, or what there is of them (at least 2 s) after a start.
    const span = Math.max(2, Math.min(PLOT_SECONDS, now - entry.history[0].t));
    const x = (t) => ((t - (now - span)) / span) * c.width;
    const y = (v) => c.height - ((v - lo) / (hi - lo)) * c.height;
    ctx.lineWidth = 1.3;
    entry.joints.forEach((j, i) => {
      ctx.strokeStyle = PALETTE[i % PALETTE.length];
      for (const [key, dash] of [['position', []], ['command', [4, 3]]]) {
        ctx.setLineDash(dash);
        ctx.beginPath();
        let started = false;
        for (const s of entry.history) {
          const v = s[key][i];
          if (v === null || v === undefined) continue;
          if (started) ctx.lineTo(x(s.t), y(v));
          else ctx.moveTo(x(s.t), y(v)), (started = true);
        }
        ctx.stroke();
      }
    });
    ctx.setLineDash([]);
  }

  // ---- header, timeline, state stream -----------------------------------------------------
  let seeking = false;

  function buildHeader(scene) {
    document.title = 'eyehand: ' + scene.rig;
    $('rig').textContent = scene.rig;
    $('mode').textContent = { live: 'live', playback: 'recording', watch: 'watching a run' }[scene.mode] || scene.mode;
    $('stop').addEventListener('click', () => post('/api/stop', { reason: 'the viewer\'s stop button' }));
    $('resume').addEventListener('click', () => post('/api/resume'));
    $('resume').hidden = scene.mode !== 'live';
    if (scene.mode === 'playback') {
      $('stop').hidden = true;
      $('timeline').hidden = false;
      const seek = $('seek');
      seek.max = scene.last_tick;
      seek.addEventListener('input', () => (seeking = true));
      seek.addEventListener('change', async () => {
        await post('/api/seek', { tick: parseInt(seek.value, 10) });
        seeking = false;
      });
      $('play').addEventListener('click', () => post('/api/play', { playing: $('play').textContent === 'Play' }));
    }
  }

  function applyState(state) {
    eyehand.state = state;
    eyehand.states += 1;
    $('clock').textContent = 'tick ' + state.tick + ', ' + state.time.toFixed(2) + ' s';
    $('status').textContent = state.status === 'ok' ? '' : state.status;
    $('activity').textContent = state.activity +
      (state.fixation_error_px !== null ? ' fixation error ' + state.fixation_error_px.toFixed(1) + ' px' : '');
    $('stopped').hidden = !state.stopped;
    if (state.playback) {
      $('play').textContent = state.playback.playing ? 'Pause' : 'Play';
      if (!seeking) $('seek').value = state.playback.tick;
      $('tickof').textContent = state.playback.tick + ' / ' + state.playback.last_tick;
    }
    if (state.links.length === links.length) {
      state.links.forEach((p, i) => setPose(links[i], p));
      dirty = true;
    }
    if (state.objects.length === objects.length) state.objects.forEach((p, i) => setPose(objects[i], p));
    drawMarks(state);
    updateGroups(state);
  }

  function connect() {
    const source = new EventSource('/api/state');
    source.onmessage = (e) => {
      mark('state');
      applyState(JSON.parse(e.data));
    };
    source.onerror = () => say('the viewer is not answering (stopped?); trying again');
    source.onopen = () => say('');
    eyehand.source = source;
  }

  async function main() {
    mark('script');
    const scene = await (await fetch('/api/scene')).json();
    mark('scene');
    eyehand.scene = scene;
    buildHeader(scene);
    buildGroups(scene);
    // The camera streams hold a connection each for good: opened after the meshes are in,
    // they do not queue the mesh requests behind the browser's few connections per host.
    await build3d(scene);
    buildCameras(scene);
    connect();
    if (!scene.links.length && !scene.objects.length) resolveReady();
  }

  main().catch((e) => say('viewer: ' + e));
})();
