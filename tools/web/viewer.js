// shadekit web viewer (docs/web-viewer.md): the package's GLSL ES variants on a lit sphere or
// torus in WebGL 1 (1.00 ES) or WebGL 2 (3.00 ES). Plain JavaScript, no dependencies; the
// variants and their line maps come from variants.js (window.SHADEKIT_VARIANTS). The scene is
// the one `shadekit render` draws (docs/render.md): same mesh, camera, light and material, so
// that the test (tests/web_viewer) can compare the pixels.
'use strict';
(function () {
  const DATA = window.SHADEKIT_VARIANTS;
  const DIFFUSE = ['Lambert', 'Oren-Nayar', 'Ashikhmin-Shirley', 'toon'];
  const SPECULAR = ['none', 'Phong', 'Blinn-Phong', 'Ashikhmin-Shirley', 'Ward', 'Cook-Torrance'];

  // ---- 4x4 matrices, column-major as GL takes them
  function mul(a, b) {
    const r = new Float32Array(16);
    for (let c = 0; c < 4; ++c)
      for (let i = 0; i < 4; ++i) {
        let s = 0;
        for (let k = 0; k < 4; ++k) s += a[k * 4 + i] * b[c * 4 + k];
        r[c * 4 + i] = s;
      }
    return r;
  }
  function identity() { const m = new Float32Array(16); m[0] = m[5] = m[10] = m[15] = 1; return m; }
  function rotation(deg, axis) {  // about x (axis 0) or y (axis 1)
    const a = deg * Math.PI / 180, c = Math.cos(a), s = Math.sin(a), m = identity();
    if (axis === 0) { m[5] = c; m[6] = s; m[9] = -s; m[10] = c; } else { m[0] = c; m[2] = -s; m[8] = s; m[10] = c; }
    return m;
  }
  function perspective(fovDeg, aspect, near, far) {  // glm::perspective (right-handed, -1..1)
    const f = 1 / Math.tan(fovDeg * Math.PI / 360), m = new Float32Array(16);
    m[0] = f / aspect; m[5] = f; m[10] = -(far + near) / (far - near); m[11] = -1;
    m[14] = -(2 * far * near) / (far - near);
    return m;
  }
  function normalMatrix(mv) {  // inverse transpose of the upper 3x3
    const a = [mv[0], mv[1], mv[2], mv[4], mv[5], mv[6], mv[8], mv[9], mv[10]];  // columns
    const A = (c, r) => a[c * 3 + r];
    const cof = (c, r) => {
      const cs = [0, 1, 2].filter(x => x !== c), rs = [0, 1, 2].filter(x => x !== r);
      const d = A(cs[0], rs[0]) * A(cs[1], rs[1]) - A(cs[1], rs[0]) * A(cs[0], rs[1]);
      return ((c + r) % 2 ? -d : d);
    };
    const det = A(0, 0) * cof(0, 0) + A(1, 0) * cof(1, 0) + A(2, 0) * cof(2, 0);
    const n = new Float32Array(9);  // (M^-1)^T = cofactor matrix / det
    for (let c = 0; c < 3; ++c) for (let r = 0; r < 3; ++r) n[c * 3 + r] = cof(c, r) / det;
    return n;
  }

  // ---- meshes (render/mesh.cpp), fitted into the unit sphere (render/camera.cpp)
  function grid(cols, rows, vertex) {
    const pos = [], nrm = [], idx = [];
    for (let i = 0; i <= rows; ++i) for (let j = 0; j <= cols; ++j) vertex(i, j, pos, nrm);
    for (let r = 0; r < rows; ++r)
      for (let c = 0; c < cols; ++c) {
        const a = r * (cols + 1) + c, b = a + 1, d = a + cols + 1, e = d + 1;
        idx.push(a, b, e, a, e, d);
      }
    return { positions: new Float32Array(pos), normals: new Float32Array(nrm), indices: new Uint16Array(idx) };
  }
  const PI = Math.fround(3.14159265358979);
  function sphere(slices, stacks) {
    return grid(slices, stacks, (i, j, p, n) => {
      const theta = (i / stacks) * PI, phi = (j / slices) * 2 * PI;
      const x = -Math.sin(theta) * Math.cos(phi), y = -Math.cos(theta), z = Math.sin(theta) * Math.sin(phi);
      p.push(x, y, z); n.push(x, y, z);
    });
  }
  function torus(slices, rings) {
    return grid(slices, rings, (i, j, p, n) => {
      const a = 2 * PI * i / rings, b = 2 * PI * j / slices, cx = Math.cos(a), cz = Math.sin(a);
      const nx = Math.cos(b) * cx, ny = Math.sin(b), nz = Math.cos(b) * cz;
      p.push(0.7 * cx + 0.3 * nx, 0.3 * ny, 0.7 * cz + 0.3 * nz); n.push(nx, ny, nz);
    });
  }
  function fitModel(pos) {
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i + 2 < pos.length; i += 3)
      for (let k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], pos[i + k]); hi[k] = Math.max(hi[k], pos[i + k]); }
    const c = [0, 1, 2].map(k => 0.5 * (lo[k] + hi[k]));
    let r = 0;
    for (let i = 0; i + 2 < pos.length; i += 3)
      r = Math.max(r, Math.hypot(pos[i] - c[0], pos[i + 1] - c[1], pos[i + 2] - c[2]));
    const s = r > 0 ? 1 / r : 1, m = identity();
    m[0] = m[5] = m[10] = s; m[12] = -s * c[0]; m[13] = -s * c[1]; m[14] = -s * c[2];
    return m;
  }
  const MESHES = {};
  function mesh(name) {
    if (!MESHES[name]) {
      const m = name === 'torus' ? torus(48, 96) : sphere(96, 48);
      m.model = fitModel(m.positions);
      m.pitch = name === 'torus' ? 55 : 0;
      MESHES[name] = m;
    }
    return MESHES[name];
  }

  // ---- line maps: an info log's "S:N" (source string S, line N as the #line directives set
  // them) -> output line -> module/file.glsl:LINE
  function stageLines(text, map) {
    const located = new Map();
    let str = 0, cur = 0;
    text.split('\n').forEach((l, k) => {
      ++cur;
      located.set(str + ':' + cur, k + 1);
      const m = /^\s*#\s*line\s+(\d+)(?:\s+(\d+))?\s*$/.exec(l);
      if (m) { cur = Number(m[1]) - 1; if (m[2] !== undefined) str = Number(m[2]); }
    });
    return function (s, n) {
      const out = located.get(s + ':' + n);
      if (out === undefined) return null;
      for (const [first, file, line, count] of map.segments)
        if (out >= first && out < first + count && file >= 0 && file < map.files.length)
          return map.files[file] + ':' + (line + out - first);
      return 'output line ' + out;
    };
  }
  function mapLog(log, text, map) {
    const where = stageLines(text, map);
    return log.replace(/(ERROR|WARNING|INFO): (\d+):(\d+):/g, (all, kind, s, n) =>
      kind + ': ' + (where(Number(s), Number(n)) || (s + ':' + n + ' (not in the line map)')) + ':');
  }

  // ---- one program in one context
  function compile(gl, type, v, stage, errors) {
    const sh = gl.createShader(type);
    gl.shaderSource(sh, v[stage]);
    gl.compileShader(sh);
    if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS))
      errors.push(stage + ' compile failed:\n' + mapLog(gl.getShaderInfoLog(sh) || '', v[stage], v[stage + '_map']));
    return sh;
  }
  function link(gl, v, errors) {
    const p = gl.createProgram();
    gl.attachShader(p, compile(gl, gl.VERTEX_SHADER, v, 'vert', errors));
    gl.attachShader(p, compile(gl, gl.FRAGMENT_SHADER, v, 'frag', errors));
    if (errors.length) return null;
    gl.linkProgram(p);
    if (!gl.getProgramParameter(p, gl.LINK_STATUS)) {
      errors.push('link failed:\n' + mapLog(gl.getProgramInfoLog(p) || '', v.frag, v.frag_map));
      return null;
    }
    return p;
  }

  // The scene's light, material and transforms as the mirrored sk_ uniforms (render/
  // shading_state.cpp), the sliders' values and the model selectors. scale multiplies the
  // material's diffuse and specular colours; ambient false leaves out every ambient term; mvp,
  // when given, replaces projection x modelview.
  function setUniforms(gl, prog, s, mv, proj, nm, scale, ambient, mvp) {
    const U = name => gl.getUniformLocation(prog, name);
    const f4 = (name, x) => { const l = U(name); if (l) gl.uniform4fv(l, x); };
    const f1 = (name, x) => { const l = U(name); if (l) gl.uniform1f(l, x); };
    const L = s.light, hv = [L[0], L[1], L[2] + 1], hn = Math.hypot(hv[0], hv[1], hv[2]);
    const a = ambient ? 1 : 0;
    f4('sk_LightSource[0].ambient', [0.05 * a, 0.05 * a, 0.05 * a, 1]);
    f4('sk_LightSource[0].diffuse', [1, 1, 1, 1]);
    f4('sk_LightSource[0].specular', [1, 1, 1, 1]);
    f4('sk_LightSource[0].position', [L[0], L[1], L[2], 0]);
    f4('sk_LightSource[0].halfVector', [hv[0] / hn, hv[1] / hn, hv[2] / hn, 0]);
    f4('sk_FrontMaterial.emission', [0, 0, 0, 1]);
    f4('sk_FrontMaterial.ambient', [0.2 * a, 0.2 * a, 0.2 * a, 1]);
    f4('sk_FrontMaterial.diffuse', [0.8 * scale, 0.45 * scale, 0.3 * scale, 1]);
    f4('sk_FrontMaterial.specular', [0.6 * scale, 0.6 * scale, 0.6 * scale, 1]);
    f1('sk_FrontMaterial.shininess', s.shininess);
    f4('sk_LightModel.ambient', [0.1 * a, 0.1 * a, 0.1 * a, 1]);
    const mat = (name, x, n) => { const l = U(name); if (l) gl['uniformMatrix' + n + 'fv'](l, false, x); };
    mat('sk_ModelViewMatrix', mv, 4);
    mat('sk_ProjectionMatrix', proj, 4);
    mat('sk_ModelViewProjectionMatrix', mvp || mul(proj, mv), 4);
    mat('sk_NormalMatrix', nm, 3);
    f1('sk_roughness', s.roughness); f1('sk_F0', s.F0); f1('sk_nu', s.nu); f1('sk_nv', s.nv);
    const i1 = (name, x) => { const l = U(name); if (l) gl.uniform1i(l, x); };
    i1('sk_diffuse_model', s.diffuse); i1('sk_specular_model', s.specular);
  }

  // The polar plot: the program's reflected radiance in a plane through N = (0, 0, 1) at the
  // azimuth phi (s.azimuth, radians) from the x axis (the plane of incidence), for the light at
  // the angle theta_i of the current light direction from the view axis, over view angles
  // -89..89 degrees. Out of the x-z plane (phi > 0) the anisotropic models show their other
  // exponent: the programs' tangent frame at this N is t1 = +y, t2 = -x (common.glsl). Each sample is one pixel drawn by the program itself:
  // the modelview maps every vertex to the eye-space point 3 V (so the shader's V is V), the
  // projection is the identity over a one-pixel viewport. No ambient terms; the material's
  // colours divided by LOBE_SCALE so that highlights up to LOBE_SCALE are not clipped at 1.
  const LOBE_SAMPLES = 90, LOBE_SCALE = 8;
  function lobe(gl, s) {
    const prog = s.prog;
    const L = s.light, ti = Math.min(Math.acos(Math.max(-1, Math.min(1, L[2] / Math.hypot(L[0], L[1], L[2])))), 89 * Math.PI / 180);
    const phi = s.azimuth || 0, cp = Math.cos(phi), sp = Math.sin(phi);
    const ls = Object.assign({}, s, { light: [Math.sin(ti) * cp, Math.sin(ti) * sp, Math.cos(ti)] });
    if (!gl.lobeQuad) {
      gl.lobeQuad = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, gl.lobeQuad);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0]), gl.STATIC_DRAW);
    }
    gl.useProgram(prog);
    gl.disable(gl.DEPTH_TEST);
    const va = gl.getAttribLocation(prog, 'sk_Vertex'), na = gl.getAttribLocation(prog, 'sk_Normal');
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.lobeQuad);
    if (va >= 0) { gl.enableVertexAttribArray(va); gl.vertexAttribPointer(va, 3, gl.FLOAT, false, 0, 0); }
    if (na >= 0) { gl.disableVertexAttribArray(na); gl.vertexAttrib3f(na, 0, 0, 1); }
    const nm = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]), values = [];
    for (let k = 0; k < LOBE_SAMPLES; ++k) {
      const to = (-89 + 178 * k / (LOBE_SAMPLES - 1)) * Math.PI / 180;
      const mv = new Float32Array(16);
      mv[12] = -3 * Math.sin(to) * cp; mv[13] = -3 * Math.sin(to) * sp; mv[14] = -3 * Math.cos(to); mv[15] = 1;
      setUniforms(gl, prog, ls, mv, identity(), nm, 1 / LOBE_SCALE, false, identity());
      gl.viewport(k, 0, 1, 1);
      gl.drawArrays(gl.TRIANGLES, 0, 6);
    }
    const px = new Uint8Array(LOBE_SAMPLES * 4);
    gl.readPixels(0, 0, LOBE_SAMPLES, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (let k = 0; k < LOBE_SAMPLES; ++k)
      values.push(LOBE_SCALE * (px[4 * k] + px[4 * k + 1] + px[4 * k + 2]) / (3 * 255));
    gl.enable(gl.DEPTH_TEST);
    return { thetaI: ti, phi: phi, values: values };
  }
  function plotLobe(canvas, l) {
    const c = canvas.getContext('2d'), w = canvas.width, h = canvas.height, ox = w / 2, oy = h - 20, R = Math.min(w / 2, h) - 30;
    c.fillStyle = '#111'; c.fillRect(0, 0, w, h);
    c.strokeStyle = '#444'; c.beginPath(); c.arc(ox, oy, R, Math.PI, 2 * Math.PI); c.moveTo(ox - R, oy); c.lineTo(ox + R, oy); c.stroke();
    const peak = Math.max(1e-6, ...l.values);
    const ray = (t, r) => [ox + r * R * Math.sin(t), oy - r * R * Math.cos(t)];
    c.strokeStyle = '#ff8'; c.beginPath(); c.moveTo(ox, oy); c.lineTo(...ray(l.thetaI, 1)); c.stroke();
    c.strokeStyle = '#6cf'; c.lineWidth = 2; c.beginPath();
    l.values.forEach((v, k) => {
      const p = ray((-89 + 178 * k / (l.values.length - 1)) * Math.PI / 180, v / peak);
      if (k) c.lineTo(...p); else c.moveTo(...p);
    });
    c.stroke(); c.lineWidth = 1;
    c.fillStyle = '#ddd'; c.font = '12px sans-serif';
    c.fillText('light at ' + (l.thetaI * 180 / Math.PI).toFixed(0) + '\u00b0 (yellow), plane at azimuth ' + (l.phi * 180 / Math.PI).toFixed(0) + '\u00b0', 8, 14);
    c.fillText('radiance over view angle, peak ' + peak.toFixed(2), 8, h - 5);
  }

  // The settings of one picture: s = {program, webgl, mesh, diffuse, specular, roughness,
  // shininess, nu, nv, F0, light: [x, y, z]}. Draws into gl's canvas; returns the errors.
  const PROGRAMS = new Map();
  function draw(gl, s) {
    const target = s.webgl === 1 ? '100es' : '300es';
    // s.specialized: the uber-program's specialization for the chosen pair ("<program>@<d>-<s>",
    // SK_DIFFUSE / SK_SPECULAR defined at build time) instead of the uber-program itself.
    const name = s.specialized ? s.program + '@' + s.diffuse + '-' + s.specular : s.program;
    const table = s.specialized ? DATA.specializations : DATA.programs;
    const v = table[name] && table[name][target];
    if (!v) return ['no program ' + name + ' for ' + target];
    const key = name + '/' + target;
    let entry = PROGRAMS.get(gl) || {};
    PROGRAMS.set(gl, entry);
    if (!(key in entry)) {
      const errors = [];
      entry[key] = { program: link(gl, v, errors), errors: errors };
    }
    const prog = entry[key].program;
    if (!prog) return entry[key].errors;
    s.prog = prog;
    const m = mesh(s.mesh);
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const turn = mul(rotation(s.pitch !== undefined ? s.pitch : m.pitch, 0), rotation(s.yaw || 0, 1));
    const view = identity(); view[14] = -3.2;
    const mv = mul(view, mul(turn, m.model));
    const proj = perspective(40, w / h, Math.max(0.05, 3.2 - 1.5), 3.2 + 1.5);
    gl.useProgram(prog);
    setUniforms(gl, prog, s, mv, proj, normalMatrix(mv), 1, true);
    if (!m.buffers) m.buffers = new Map();
    if (!m.buffers.has(gl)) {
      const mk = (target, data) => { const b = gl.createBuffer(); gl.bindBuffer(target, b); gl.bufferData(target, data, gl.STATIC_DRAW); return b; };
      m.buffers.set(gl, [mk(gl.ARRAY_BUFFER, m.positions), mk(gl.ARRAY_BUFFER, m.normals), mk(gl.ELEMENT_ARRAY_BUFFER, m.indices)]);
    }
    const [pb, nb, ib] = m.buffers.get(gl);
    const attr = (name, b) => {
      const a = gl.getAttribLocation(prog, name);
      if (a < 0) return;
      gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.enableVertexAttribArray(a); gl.vertexAttribPointer(a, 3, gl.FLOAT, false, 0, 0);
    };
    attr('sk_Vertex', pb); attr('sk_Normal', nb);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.viewport(0, 0, w, h);
    gl.enable(gl.DEPTH_TEST);
    gl.clearColor(0.1, 0.1, 0.12, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.drawElements(gl.TRIANGLES, m.indices.length, gl.UNSIGNED_SHORT, 0);
    const errors = [];
    for (let e = gl.getError(), n = 0; e !== gl.NO_ERROR && n < 8; e = gl.getError(), ++n) errors.push('GL error 0x' + e.toString(16));
    return errors;
  }
  function context(canvas, webgl, antialias) {
    const o = { antialias: antialias, alpha: false, preserveDrawingBuffer: true };
    return canvas.getContext(webgl === 1 ? 'webgl' : 'webgl2', o);
  }

  // ---- test mode: window.SHADEKIT_TEST = {size, cases: [settings + name]} renders every case
  // without antialiasing and writes {cases: [{name, version, errors, rgb (base64, bottom row
  // first), lobes (where the case asks)}]} into <pre id="result"> for --dump-dom (tests/web_viewer).
  function runTests(t) {
    const out = { cases: [] }, contexts = {};  // one context per WebGL version, reused
    for (const c of t.cases) {
      if (!contexts[c.webgl]) {
        const canvas = document.createElement('canvas');
        canvas.width = canvas.height = t.size;
        contexts[c.webgl] = context(canvas, c.webgl, false);
      }
      const gl = contexts[c.webgl];
      const r = { name: c.name, errors: [] };
      if (!gl) { r.errors.push('no WebGL ' + c.webgl + ' context'); out.cases.push(r); continue; }
      r.version = gl.getParameter(gl.VERSION);
      r.errors = draw(gl, c);
      if (!r.errors.length) {
        const px = new Uint8Array(t.size * t.size * 4);
        gl.readPixels(0, 0, t.size, t.size, gl.RGBA, gl.UNSIGNED_BYTE, px);
        let bin = '';
        for (let i = 0; i < px.length; i += 4) bin += String.fromCharCode(px[i], px[i + 1], px[i + 2]);
        r.rgb = btoa(bin);
        // c.lobes: the polar plot's samples at these azimuths (degrees), as the page plots them.
        if (c.lobes) r.lobes = c.lobes.map(deg => lobe(gl, Object.assign({}, c, { azimuth: deg * Math.PI / 180 })).values);
      }
      out.cases.push(r);
    }
    document.getElementById('errors').textContent =
      out.cases.filter(r => r.errors.length).map(r => r.name + ':\n' + r.errors.join('\n')).join('\n');
    document.getElementById('result').textContent = JSON.stringify(out);
  }

  // ---- the interactive page
  function ui() {
    const $ = id => document.getElementById(id);
    const s = { program: 'uber', webgl: 2, mesh: 'sphere', diffuse: 0, specular: 2, roughness: 0.3,
                shininess: 32, nu: 100, nv: 100, F0: -1, light: [0.5, 0.7, 1] };
    const names = Object.keys(DATA.programs);
    if (!DATA.programs[s.program]) s.program = names[0];
    const fill = (sel, items) => items.forEach((t, i) => { const o = document.createElement('option'); o.value = i; o.textContent = t; sel.appendChild(o); });
    fill($('program'), names); $('program').value = names.indexOf(s.program);
    fill($('diffuse'), DIFFUSE); $('diffuse').value = s.diffuse;
    fill($('specular'), SPECULAR); $('specular').value = s.specular;
    const canvas = $('view');
    const gls = {};
    const logSlider = (id) => Math.round(Math.pow(10, Number($(id).value)));
    function update() {
      s.program = names[Number($('program').value)];
      s.webgl = Number($('webgl').value);
      s.mesh = $('mesh').value;
      s.diffuse = Number($('diffuse').value);
      s.specular = Number($('specular').value);
      s.roughness = Number($('roughness').value);
      s.shininess = Number($('shininess').value);
      s.nu = logSlider('nu'); s.nv = logSlider('nv');
      s.azimuth = Number($('azimuth').value) * Math.PI / 180;
      s.F0 = $('f0_ms').checked ? -1 : Number($('f0').value);
      const spec = DATA.programs[s.program].specialized, pairs = DATA.programs[s.program].specializations;
      $('diffuse').disabled = $('specular').disabled = !!spec;
      $('specialize').disabled = !pairs;
      s.specialized = !!pairs && $('specialize').checked;
      $('program_note').textContent = spec ? 'specialized: ' + spec
        : s.specialized ? 'specialized program ' + s.program + '@' + s.diffuse + '-' + s.specular + ' (SK_DIFFUSE, SK_SPECULAR defined)'
        : 'uber-program: models chosen by uniforms';
      $('values').textContent = 'roughness ' + s.roughness.toFixed(2) + '  shininess ' + s.shininess +
        '  nu ' + s.nu + '  nv ' + s.nv + '  F0 ' + (s.F0 < 0 ? 'M_s' : s.F0.toFixed(2)) +
        '  light (' + s.light.map(x => x.toFixed(2)).join(', ') + ')';
      const key = 'webgl' + s.webgl;
      if (!gls[key]) {  // one canvas per WebGL version: a canvas keeps its first context kind
        const c = document.createElement('canvas');
        c.width = canvas.width; c.height = canvas.height;
        gls[key] = { canvas: c, gl: context(c, s.webgl, true) };
      }
      const g = gls[key];
      if (!g.gl) { $('errors').textContent = 'this browser has no WebGL ' + s.webgl; return; }
      const errors = draw(g.gl, s);
      $('errors').textContent = errors.length ? s.program + (s.specialized ? '@' + s.diffuse + '-' + s.specular : '') + ' (' + (s.webgl === 1 ? '100es' : '300es') + '):\n' + errors.join('\n') : '';
      $('context').textContent = g.gl.getParameter(g.gl.VERSION);
      canvas.getContext('2d').drawImage(g.canvas, 0, 0);
      if (!errors.length) plotLobe($('plot'), lobe(g.gl, s));
    }
    document.querySelectorAll('select, input').forEach(e => e.addEventListener('input', update));
    let dragging = false;
    const drag = (e) => {
      if (!dragging) return;
      const r = canvas.getBoundingClientRect();
      let x = 2 * (e.clientX - r.left) / r.width - 1, y = 1 - 2 * (e.clientY - r.top) / r.height;
      const d = Math.hypot(x, y);
      if (d > 1) { x /= d; y /= d; }
      s.light = [x, y, Math.sqrt(Math.max(0, 1 - x * x - y * y))];
      update();
    };
    canvas.addEventListener('pointerdown', e => { dragging = true; canvas.setPointerCapture(e.pointerId); drag(e); });
    canvas.addEventListener('pointermove', drag);
    canvas.addEventListener('pointerup', () => { dragging = false; });
    update();
  }

  window.addEventListener('error', e => {
    const r = document.getElementById('result');
    if (r && window.SHADEKIT_TEST) r.textContent = JSON.stringify({ error: String(e.message) });
  });
  if (window.SHADEKIT_TEST) runTests(window.SHADEKIT_TEST); else ui();
})();
