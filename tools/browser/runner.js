// shadekit's browser backend, evaluated once in a blank page (tools/browser/browser_jobs.cpp):
// sk_run(job) draws one GPU job, as the GL runner (tools/run/gpu_batch.cpp) does: the
// inputs as RGBA32F textures read texel for texel, a full-screen quad, the result read back
// from an RGBA32F render target unclamped. WebGL 1 runs the 1.00 ES programs (float textures
// and render targets from OES_texture_float and WEBGL_color_buffer_float), WebGL 2 the 3.00
// ES ones (EXT_color_buffer_float). Floats cross the protocol as base64 of their bytes, so
// every bit (NaN and infinities included) arrives as it left.
'use strict';
var sk = { contexts: {}, program: null };

function sk_b64_to_f32(text) {
  var bin = atob(text), bytes = new Uint8Array(bin.length);
  for (var i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

function sk_f32_to_b64(floats) {
  var bytes = new Uint8Array(floats.buffer, floats.byteOffset, floats.byteLength), parts = [];
  for (var i = 0; i < bytes.length; i += 0x8000)  // apply() has an argument limit
    parts.push(String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000)));
  return btoa(parts.join(''));
}

// The context of one WebGL version, made once: {gl, error, version, renderer}.
function sk_context(webgl) {
  if (sk.contexts[webgl]) return sk.contexts[webgl];
  var c = { gl: null, error: '', version: '', renderer: '' };
  sk.contexts[webgl] = c;
  var canvas = document.createElement('canvas');
  canvas.width = canvas.height = 1;
  var attrs = { alpha: true, depth: false, stencil: false, antialias: false,
                premultipliedAlpha: false, preserveDrawingBuffer: false };
  var gl = canvas.getContext(webgl === 2 ? 'webgl2' : 'webgl', attrs);
  if (!gl) { c.error = 'this browser gives no WebGL ' + webgl + ' context'; return c; }
  var need = webgl === 2 ? ['EXT_color_buffer_float'] : ['OES_texture_float', 'WEBGL_color_buffer_float'];
  for (var i = 0; i < need.length; ++i)
    if (!gl.getExtension(need[i])) { c.error = 'WebGL ' + webgl + ' without ' + need[i] + ' (float render targets)'; return c; }
  var info = gl.getExtension('WEBGL_debug_renderer_info');
  c.version = gl.getParameter(gl.VERSION);
  c.renderer = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  gl.disable(gl.DITHER);  // on by default in WebGL; a float target must get the values as computed
  c.gl = gl;
  c.quad = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, c.quad);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1]), gl.STATIC_DRAW);
  return c;
}

function sk_info(webgl) {
  var c = sk_context(webgl);
  return { error: c.error, version: c.version, renderer: c.renderer, agent: navigator.userAgent };
}

function sk_build(gl, job) {
  var p = sk.program;
  if (p && p.gl === gl && p.vertex === job.vertex && p.fragment === job.fragment) return p;
  if (p) p.gl.deleteProgram(p.program);
  sk.program = null;
  var logs = [], shaders = [[gl.VERTEX_SHADER, job.vertex, 'vertex'], [gl.FRAGMENT_SHADER, job.fragment, 'fragment']];
  var prog = gl.createProgram(), compiled = true;
  for (var i = 0; i < 2; ++i) {
    var s = gl.createShader(shaders[i][0]);
    gl.shaderSource(s, shaders[i][1]);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
      compiled = false;
      logs.push('(' + shaders[i][2] + ' shader)\n' + gl.getShaderInfoLog(s));
    }
    gl.attachShader(prog, s);
    gl.deleteShader(s);  // freed with the program
  }
  if (!compiled) { gl.deleteProgram(prog); return { error: 'compile failed ' + logs.join('\n') }; }
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) {
    var log = gl.getProgramInfoLog(prog);
    gl.deleteProgram(prog);
    return { error: 'link failed: ' + log };
  }
  sk.program = { gl: gl, program: prog, vertex: job.vertex, fragment: job.fragment };
  return sk.program;
}

// One job: {webgl: 1|2, vertex, fragment, width, height, inputs: [base64, ...]} ->
// {ok, error, output: base64 of width*height*4 floats, rows from the bottom as glReadPixels}.
function sk_run(job) {
  var c = sk_context(job.webgl);
  if (!c.gl) return { ok: false, error: c.error };
  var gl = c.gl, w = job.width, h = job.height, made = [], result;
  try {
    var p = sk_build(gl, job);
    if (p.error) return { ok: false, error: p.error };
    gl.useProgram(p.program);
    var internal = job.webgl === 2 ? gl.RGBA32F : gl.RGBA;
    for (var i = 0; i < job.inputs.length; ++i) {
      var t = gl.createTexture();
      made.push(['texture', t]);
      gl.activeTexture(gl.TEXTURE0 + i);
      gl.bindTexture(gl.TEXTURE_2D, t);
      // Nearest texels, no mipmaps: float32 textures are not filterable without an extension.
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, w, h, 0, gl.RGBA, gl.FLOAT, sk_b64_to_f32(job.inputs[i]));
      var loc = gl.getUniformLocation(p.program, 'sk_in' + i);
      if (loc) gl.uniform1i(loc, i);
    }
    var size = gl.getUniformLocation(p.program, 'sk_in_size');
    if (size) gl.uniform2f(size, w, h);
    var target = gl.createTexture();
    made.push(['texture', target]);
    gl.activeTexture(gl.TEXTURE0 + job.inputs.length);
    gl.bindTexture(gl.TEXTURE_2D, target);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, internal, w, h, 0, gl.RGBA, gl.FLOAT, null);
    var fb = gl.createFramebuffer();
    made.push(['framebuffer', fb]);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
    var status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE)
      return { ok: false, error: 'framebuffer: the RGBA32F render target is incomplete (0x' + status.toString(16) + ')' };
    gl.viewport(0, 0, w, h);
    var pos = gl.getAttribLocation(p.program, 'sk_Vertex');
    if (pos < 0) return { ok: false, error: 'the vertex shader has no attribute sk_Vertex' };
    gl.bindBuffer(gl.ARRAY_BUFFER, c.quad);
    gl.vertexAttribPointer(pos, 2, gl.FLOAT, false, 8, 0);
    gl.enableVertexAttribArray(pos);
    gl.drawArrays(gl.TRIANGLES, 0, 6);
    gl.disableVertexAttribArray(pos);
    var out = new Float32Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, out);
    var err = gl.getError();
    if (err !== gl.NO_ERROR) return { ok: false, error: 'WebGL error 0x' + err.toString(16) + ' after the draw' };
    if (gl.isContextLost()) return { ok: false, error: 'the WebGL context was lost' };
    result = { ok: true, error: '', output: sk_f32_to_b64(out) };
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    for (var k = 0; k < made.length; ++k)
      if (made[k][0] === 'texture') gl.deleteTexture(made[k][1]); else gl.deleteFramebuffer(made[k][1]);
    gl.useProgram(null);
  }
  return result;
}
