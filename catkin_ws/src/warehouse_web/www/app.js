/* warehouse_web – operator live view.
 * Plain ES2017, no dependencies. Talks to the server described in web_schema.md:
 *   GET  api/map, WebSocket ws, POST api/order, POST api/vehicles/<name>/service
 * All URLs are relative (the page may live behind a path prefix) and carry ?token=... when the page's URL has one.
 * Every string that comes from the server reaches the DOM through textContent / attributes only.
 */
(function () {
  'use strict';

  // ------------------------------------------------------------------ helpers
  const $ = (id) => document.getElementById(id);

  const TOKEN = new URLSearchParams(window.location.search).get('token') || '';

  function withToken(url) {
    if (!TOKEN) return url;
    return url + (url.indexOf('?') >= 0 ? '&' : '?') + 'token=' + encodeURIComponent(TOKEN);
  }

  function wsUrl() {
    // Same directory as the page: /prefix/index.html -> /prefix/ws
    const u = new URL('ws', window.location.href);
    u.protocol = (window.location.protocol === 'https:') ? 'wss:' : 'ws:';
    u.search = '';
    u.hash = '';
    return withToken(u.toString());
  }

  function el(tag, cls, text) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }

  function setText(node, text) {
    const s = String(text);
    if (node.textContent !== s) node.textContent = s;
  }

  function setAttr(node, name, value) {
    const s = String(value);
    if (node.getAttribute(name) !== s) node.setAttribute(name, s);
  }

  function num(v, fallback) {
    const n = Number(v);
    return Number.isFinite(n) ? n : (fallback === undefined ? 0 : fallback);
  }

  function fmt(v, digits) {
    const n = Number(v);
    return Number.isFinite(n) ? n.toFixed(digits) : '–';
  }

  function fmtClock(t) {
    const n = Number(t);
    if (!Number.isFinite(n)) return '--:--';
    const total = Math.max(0, Math.floor(n));
    const m = Math.floor(total / 60);
    const s = total % 60;
    return (m < 10 ? '0' : '') + m + ':' + (s < 10 ? '0' : '') + s;
  }

  function str(v) {
    return (v === undefined || v === null) ? '' : String(v);
  }

  function hashString(s) {                  // FNV-1a, 32 bit
    let h = 0x811c9dc5;
    for (let i = 0; i < s.length; i++) {
      h ^= s.charCodeAt(i);
      h = Math.imul(h, 0x01000193) >>> 0;
    }
    return h >>> 0;
  }

  const vehicleColorCache = new Map();
  function vehicleColor(name) {             // a stable colour per vehicle name
    let c = vehicleColorCache.get(name);
    if (!c) {
      const h = hashString(name);
      const hue = h % 360;
      const light = 36 + ((h >>> 9) % 3) * 6;   // 36, 42 or 48 %
      c = 'hsl(' + hue + ', 78%, ' + light + '%)';
      vehicleColorCache.set(name, c);
    }
    return c;
  }

  // pallet colours: avoid the state colours (green, orange, purple, grey, red, black)
  const PALLET_PALETTE = ['#f2c12e', '#3cc8d8', '#f48fc4', '#c49a6c', '#b5dc5a', '#9fb4ff', '#ffab7a', '#7fe0c0'];
  const palletColorMap = new Map();
  function palletColor(type) {
    const t = str(type);
    let c = palletColorMap.get(t);
    if (!c) {
      c = 'hsl(' + (hashString(t) % 360) + ', 85%, 68%)';
      palletColorMap.set(t, c);
    }
    return c;
  }

  function chip(type) {
    const c = el('span', 'chip', type === '' ? '?' : type);
    c.style.background = palletColor(type);
    c.title = 'pallet type ' + type;
    return c;
  }

  const STATE_COLORS = {
    moving: '#23a047', waiting: '#ef8a17', lifting: '#8e44ad',
    idle: '#8a939e', fault: '#d7263d', offline: '#1a1a1a'
  };
  const KNOWN_STATES = Object.keys(STATE_COLORS);
  const ALARM_KINDS = ['fault', 'offline', 'online', 'refused', 'undeliverable', 'collision', 'service'];
  const SEVERE_ALARMS = new Set(['fault', 'offline', 'refused', 'undeliverable', 'collision']);

  function stateOf(v) {
    const s = str(v.state);
    return KNOWN_STATES.indexOf(s) >= 0 ? s : 'idle';
  }

  // ------------------------------------------------------------------ app state
  let map = null;              // processed map (see setMap)
  let mapRevision = null;
  let mapInFlight = false;
  let mapTimer = null;
  let lastMapAttempt = 0;
  let latest = null;           // latest state frame
  let frames = 0;
  let selected = null;         // selected vehicle name

  document.body.dataset.frames = '0';
  document.body.dataset.connected = 'false';

  // ------------------------------------------------------------------ map
  function needMap() {
    if (!map) return true;
    return !!(latest && latest.map_revision !== undefined && latest.map_revision !== mapRevision);
  }

  function requestMap() {
    if (mapInFlight || mapTimer || !needMap()) return;
    const wait = lastMapAttempt ? Math.max(0, lastMapAttempt + 2000 - Date.now()) : 0;
    if (wait > 0) {
      mapTimer = setTimeout(() => { mapTimer = null; requestMap(); }, wait);
      return;
    }
    fetchMap();
  }

  async function fetchMap() {
    mapInFlight = true;
    lastMapAttempt = Date.now();
    try {
      const res = await fetch(withToken('api/map'), { cache: 'no-store', headers: { 'Accept': 'application/json' } });
      if (!res.ok) {
        let msg = 'HTTP ' + res.status;
        try { const b = await res.json(); if (b && b.error) msg += ': ' + b.error; } catch (e) { /* not JSON */ }
        throw new Error(msg);
      }
      setMap(await res.json());
    } catch (e) {
      if (!map) showCanvasNote('Map not available (' + (e && e.message ? e.message : 'error') + '), retrying…');
    } finally {
      mapInFlight = false;
      if (needMap()) requestMap();
    }
  }

  function validBounds(b) {
    return b && [b.min_x, b.min_y, b.max_x, b.max_y].every((v) => Number.isFinite(Number(v))) &&
      Number(b.max_x) > Number(b.min_x) && Number(b.max_y) > Number(b.min_y);
  }

  function setMap(m) {
    if (!m || typeof m !== 'object') throw new Error('bad map');
    const nodes = Array.isArray(m.nodes) ? m.nodes : [];
    const arcs = Array.isArray(m.arcs) ? m.arcs : [];
    const nodesById = new Map();
    nodes.forEach((n) => nodesById.set(n.id, n));
    const arcsById = new Map();
    arcs.forEach((a) => {
      let pts = Array.isArray(a.points) ? a.points.filter((p) => Array.isArray(p) && p.length >= 2) : [];
      if (pts.length < 2) {                  // fall back to the end nodes
        const f = nodesById.get(a.from), t = nodesById.get(a.to);
        pts = (f && t) ? [[f.x, f.y], [t.x, t.y]] : [];
      }
      arcsById.set(a.id, { id: a.id, oneway: !!a.oneway, points: pts.map((p) => [num(p[0]), num(p[1])]) });
    });

    let bounds = validBounds(m.bounds) ? {
      min_x: Number(m.bounds.min_x), min_y: Number(m.bounds.min_y),
      max_x: Number(m.bounds.max_x), max_y: Number(m.bounds.max_y)
    } : null;
    if (!bounds) {                           // derive from what we have
      let xs = [], ys = [];
      nodes.forEach((n) => { xs.push(num(n.x)); ys.push(num(n.y)); });
      const f = m.floor;
      if (f && f.resolution > 0) {
        xs.push(num(f.origin_x), num(f.origin_x) + f.width * f.resolution);
        ys.push(num(f.origin_y), num(f.origin_y) + f.height * f.resolution);
      }
      if (xs.length) {
        bounds = { min_x: Math.min.apply(null, xs) - 1, max_x: Math.max.apply(null, xs) + 1,
                   min_y: Math.min.apply(null, ys) - 1, max_y: Math.max.apply(null, ys) + 1 };
      } else {
        bounds = { min_x: 0, min_y: 0, max_x: 10, max_y: 10 };
      }
    }

    const veh = m.vehicle || {};
    const types = [];
    nodes.forEach((n) => {
      const t = str(n.pallet_type);
      if (n.kind === 'loading' && t && types.indexOf(t) < 0) types.push(t);
    });
    types.sort((a, b) => a.localeCompare(b, undefined, { numeric: true }));
    types.forEach((t, i) => { if (i < PALLET_PALETTE.length) palletColorMap.set(t, PALLET_PALETTE[i]); });

    map = {
      revision: m.map_revision,
      name: str(m.map_name),
      bounds: bounds,
      floor: (m.floor && m.floor.resolution > 0 && Array.isArray(m.floor.runs)) ? m.floor : null,
      nodes: nodes,
      nodesById: nodesById,
      arcsById: arcsById,
      vehicle: {
        length: num(veh.length, 1.0) || 1.0,
        width: num(veh.width, 0.8) || 0.8,
        load_length: num(veh.load_length, 1.2) || 1.2,
        load_width: num(veh.load_width, 0.8) || 0.8
      },
      trucks: nodes.filter((n) => n.kind === 'unloading' && str(n.name)).map((n) => str(n.name)),
      palletTypes: types
    };
    mapRevision = m.map_revision;
    // lets the narrow (stacked) layout give the canvas the map's proportions
    const aspect = (bounds.max_x - bounds.min_x) / (bounds.max_y - bounds.min_y);
    box.style.setProperty('--map-aspect', String(Math.max(0.4, Math.min(4, aspect))));
    setText($('map-name'), map.name || '(unnamed map)');
    $('map-name').title = 'Map ' + (map.name || '') + ', revision ' + str(m.map_revision);
    hideCanvasNote();
    refreshOrderChoices();
    buildStatic();
    drawNow();
  }

  // ------------------------------------------------------------------ canvas
  const canvas = $('floor');
  const ctx = canvas.getContext('2d');
  const box = $('canvas-box');
  let dpr = 1;
  let view = null;               // {s, ox, oy}: device px = (ox + x*s, oy - y*s)
  let staticLayer = null;        // offscreen canvas: floor, lanes, nodes
  let drawPending = false;

  function showCanvasNote(text) { const n = $('canvas-note'); n.textContent = text; n.hidden = false; }
  function hideCanvasNote() { $('canvas-note').hidden = true; }

  function resizeCanvas() {
    dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(box.clientWidth * dpr));
    const h = Math.max(1, Math.round(box.clientHeight * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
      buildStatic();
      drawNow();
    }
  }

  function computeView() {
    if (!map) { view = null; return; }
    const b = map.bounds;
    const W = canvas.width, H = canvas.height;
    const margin = 18 * dpr, bottom = 32 * dpr;     // the bottom margin keeps the scale bar off the map
    const bw = b.max_x - b.min_x, bh = b.max_y - b.min_y;
    const s = Math.max(1e-6, Math.min((W - 2 * margin) / bw, (H - margin - bottom) / bh));
    view = {
      s: s,
      ox: (W - bw * s) / 2 - b.min_x * s,
      oy: margin + (H - margin - bottom + bh * s) / 2 + b.min_y * s
    };
  }

  const X = (x) => view.ox + x * view.s;
  const Y = (y) => view.oy - y * view.s;

  function polyPath(c, pts) {
    c.moveTo(X(pts[0][0]), Y(pts[0][1]));
    for (let i = 1; i < pts.length; i++) c.lineTo(X(pts[i][0]), Y(pts[i][1]));
  }

  function labelText(c, text, x, y, color, font) {
    c.font = font;
    c.lineJoin = 'round';
    c.lineWidth = 3 * dpr;
    c.strokeStyle = 'rgba(255,255,255,0.92)';
    c.strokeText(text, x, y);
    c.fillStyle = color;
    c.fillText(text, x, y);
  }

  function niceStep(target) {
    const steps = [0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
    for (let i = 0; i < steps.length; i++) if (steps[i] >= target) return steps[i];
    return steps[steps.length - 1];
  }

  function buildStatic() {
    computeView();
    if (!view) { staticLayer = null; return; }
    if (!staticLayer) staticLayer = document.createElement('canvas');
    staticLayer.width = canvas.width;
    staticLayer.height = canvas.height;
    const c = staticLayer.getContext('2d');
    const s = view.s;
    const b = map.bounds;
    c.setTransform(1, 0, 0, 1, 0, 0);
    c.fillStyle = '#eef1f5';
    c.fillRect(0, 0, staticLayer.width, staticLayer.height);

    // hall area
    const hx0 = Math.round(X(b.min_x)), hx1 = Math.round(X(b.max_x));
    const hy0 = Math.round(Y(b.max_y)), hy1 = Math.round(Y(b.min_y));
    c.fillStyle = '#ffffff';
    c.fillRect(hx0, hy0, hx1 - hx0, hy1 - hy0);

    // 5 m (or so) grid
    const gstep = niceStep(60 * dpr / s);
    c.strokeStyle = '#edf0f4';
    c.lineWidth = 1;
    c.beginPath();
    for (let gx = Math.ceil(b.min_x / gstep) * gstep; gx <= b.max_x; gx += gstep) {
      const px = Math.round(X(gx)) + 0.5; c.moveTo(px, hy0); c.lineTo(px, hy1);
    }
    for (let gy = Math.ceil(b.min_y / gstep) * gstep; gy <= b.max_y; gy += gstep) {
      const py = Math.round(Y(gy)) + 0.5; c.moveTo(hx0, py); c.lineTo(hx1, py);
    }
    c.stroke();

    // floor: one rectangle per occupied run, edges snapped to device pixels (no seams)
    const f = map.floor;
    if (f) {
      const res = Number(f.resolution), fx = num(f.origin_x), fy = num(f.origin_y);
      c.fillStyle = '#4a525e';
      const runs = f.runs;
      for (let i = 0; i < runs.length; i++) {
        const r = runs[i];
        if (!r || r.length < 3) continue;
        const row = r[0], c0 = r[1], c1 = r[2];
        const left = Math.round(X(fx + c0 * res));
        const right = Math.round(X(fx + (c1 + 1) * res));
        const top = Math.round(Y(fy + (row + 1) * res));
        const bottom = Math.round(Y(fy + row * res));
        c.fillRect(left, top, Math.max(1, right - left), Math.max(1, bottom - top));
      }
    }

    // lanes
    const laneW = Math.max(1.5 * dpr, Math.min(3 * dpr, 0.12 * s));
    c.strokeStyle = '#a3b1c2';
    c.lineWidth = laneW;
    c.lineCap = 'round';
    c.lineJoin = 'round';
    c.beginPath();
    map.arcsById.forEach((a) => { if (a.points.length >= 2) polyPath(c, a.points); });
    c.stroke();

    // one-way arrows at the middle of each one-way lane
    c.fillStyle = '#6f8197';
    const ah = Math.max(5 * dpr, Math.min(9 * dpr, 0.45 * s));
    map.arcsById.forEach((a) => {
      if (!a.oneway || a.points.length < 2) return;
      const mid = polyMid(a.points);
      if (!mid) return;
      const px = X(mid.x), py = Y(mid.y);
      const ang = Math.atan2(-mid.dy, mid.dx);
      c.save();
      c.translate(px, py);
      c.rotate(ang);
      c.beginPath();
      c.moveTo(ah * 0.6, 0);
      c.lineTo(-ah * 0.5, ah * 0.5);
      c.lineTo(-ah * 0.5, -ah * 0.5);
      c.closePath();
      c.fill();
      c.restore();
    });

    // nodes
    c.textAlign = 'center';
    c.textBaseline = 'top';
    const labelFont = '600 ' + Math.round(11 * dpr) + 'px system-ui, sans-serif';
    const smallFont = Math.round(10 * dpr) + 'px system-ui, sans-serif';
    map.nodes.forEach((n) => {
      const px = X(num(n.x)), py = Y(num(n.y));
      const name = str(n.name);
      if (n.kind === 'loading' || n.kind === 'unloading') {
        const side = Math.max(12 * dpr, 1.0 * s);
        c.fillStyle = n.kind === 'loading' ? '#2e9e4f' : '#2266cc';
        c.fillRect(px - side / 2, py - side / 2, side, side);
        c.strokeStyle = n.kind === 'loading' ? '#1b6b33' : '#173f80';
        c.lineWidth = 1.5 * dpr;
        c.strokeRect(px - side / 2, py - side / 2, side, side);
        if (n.kind === 'loading' && str(n.pallet_type)) {
          c.fillStyle = '#ffffff';
          c.font = '700 ' + Math.round(Math.min(side * 0.6, 12 * dpr)) + 'px system-ui, sans-serif';
          c.textBaseline = 'middle';
          c.fillText(str(n.pallet_type), px, py + 0.5);
          c.textBaseline = 'top';
        }
        if (name) labelText(c, name, px, py + side / 2 + 2 * dpr, n.kind === 'loading' ? '#14532d' : '#173f80', labelFont);
      } else if (n.kind === 'dock') {
        const side = Math.max(9 * dpr, 0.8 * s);
        c.fillStyle = '#a7b0ba';
        c.fillRect(px - side / 2, py - side / 2, side, side);
        c.strokeStyle = '#6b7480';
        c.lineWidth = 1 * dpr;
        c.strokeRect(px - side / 2, py - side / 2, side, side);
        if (name) labelText(c, name, px, py + side / 2 + 1 * dpr, '#4a5565', smallFont);
      } else {
        c.fillStyle = '#8796a8';
        c.beginPath();
        c.arc(px, py, Math.max(1.5 * dpr, Math.min(3 * dpr, 0.1 * s)), 0, Math.PI * 2);
        c.fill();
      }
    });

    // scale bar
    const len = niceStep(90 * dpr / s);
    const sx0 = 12 * dpr, sy0 = staticLayer.height - 10 * dpr;
    c.fillStyle = 'rgba(255,255,255,0.85)';
    c.fillRect(sx0 - 6 * dpr, sy0 - 18 * dpr, len * s + 12 * dpr + 40 * dpr, 24 * dpr);
    c.strokeStyle = '#1b2430';
    c.lineWidth = 2 * dpr;
    c.beginPath();
    c.moveTo(sx0, sy0 - 6 * dpr); c.lineTo(sx0, sy0); c.lineTo(sx0 + len * s, sy0); c.lineTo(sx0 + len * s, sy0 - 6 * dpr);
    c.stroke();
    c.fillStyle = '#1b2430';
    c.font = smallFont;
    c.textAlign = 'left';
    c.textBaseline = 'bottom';
    c.fillText(len + ' m', sx0 + len * s + 6 * dpr, sy0 + 2 * dpr);
  }

  function polyMid(pts) {
    let total = 0;
    for (let i = 1; i < pts.length; i++) total += Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
    if (total <= 0) return null;
    let acc = 0;
    const half = total / 2;
    for (let i = 1; i < pts.length; i++) {
      const dx = pts[i][0] - pts[i - 1][0], dy = pts[i][1] - pts[i - 1][1];
      const l = Math.hypot(dx, dy);
      if (acc + l >= half && l > 0) {
        const t = (half - acc) / l;
        return { x: pts[i - 1][0] + dx * t, y: pts[i - 1][1] + dy * t, dx: dx, dy: dy };
      }
      acc += l;
    }
    return null;
  }

  function scheduleDraw() {
    if (drawPending) return;
    drawPending = true;
    window.requestAnimationFrame(() => { drawPending = false; drawNow(); });
  }

  function drawNow() {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!view || !staticLayer) return;
    ctx.drawImage(staticLayer, 0, 0);
    if (!latest || !Array.isArray(latest.vehicles)) return;
    const vehicles = latest.vehicles;
    const arcs = map.arcsById;

    // routes: the rest thin dashed, granted thick – in the vehicle's own colour
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.globalAlpha = 0.75;
    ctx.setLineDash([5 * dpr, 4 * dpr]);
    ctx.lineWidth = 1.5 * dpr;
    for (let i = 0; i < vehicles.length; i++) {
      const v = vehicles[i];
      if (!Array.isArray(v.route) || !v.route.length) continue;
      const granted = Array.isArray(v.granted) ? v.granted : [];
      let any = false;
      ctx.beginPath();
      for (let k = 0; k < v.route.length; k++) {
        const id = v.route[k];
        if (granted.indexOf(id) >= 0) continue;
        const a = arcs.get(id);
        if (a && a.points.length >= 2) { polyPath(ctx, a.points); any = true; }
      }
      if (any) { ctx.strokeStyle = vehicleColor(str(v.name)); ctx.stroke(); }
    }
    ctx.setLineDash([]);
    ctx.globalAlpha = 0.85;
    ctx.lineWidth = Math.max(3.5 * dpr, Math.min(7 * dpr, 0.25 * view.s));
    for (let i = 0; i < vehicles.length; i++) {
      const v = vehicles[i];
      if (!Array.isArray(v.granted) || !v.granted.length) continue;
      let any = false;
      ctx.beginPath();
      for (let k = 0; k < v.granted.length; k++) {
        const a = arcs.get(v.granted[k]);
        if (a && a.points.length >= 2) { polyPath(ctx, a.points); any = true; }
      }
      if (any) { ctx.strokeStyle = vehicleColor(str(v.name)); ctx.stroke(); }
    }
    ctx.globalAlpha = 1;

    // vehicles
    const s = view.s;
    const minPx = 6 * dpr;
    const VL = Math.max(minPx, map.vehicle.length * s), VW = Math.max(minPx * 0.8, map.vehicle.width * s);
    const LL = Math.max(minPx, map.vehicle.load_length * s), LW = Math.max(minPx * 0.8, map.vehicle.load_width * s);
    let sel = null;
    for (let i = 0; i < vehicles.length; i++) {
      const v = vehicles[i];
      const px = X(num(v.x)), py = Y(num(v.y));
      const st = stateOf(v);
      const col = STATE_COLORS[st];
      ctx.save();
      ctx.translate(px, py);
      ctx.rotate(-num(v.theta));
      if (v.in_service === false) ctx.globalAlpha = 0.38;
      ctx.fillStyle = col;
      ctx.fillRect(-VL / 2, -VW / 2, VL, VW);
      if (v.loaded) {
        ctx.fillStyle = palletColor(str(v.pallet_type));
        ctx.fillRect(-LL / 2, -LW / 2, LL, LW);
        ctx.lineWidth = 1 * dpr;
        ctx.strokeStyle = 'rgba(0,0,0,0.45)';
        ctx.strokeRect(-LL / 2, -LW / 2, LL, LW);
        // the vehicle's state stays visible as a thick frame
        ctx.lineWidth = Math.max(2 * dpr, Math.min(VW * 0.22, 4 * dpr));
        ctx.strokeStyle = col;
        const inset = ctx.lineWidth / 2;
        ctx.strokeRect(-VL / 2 + inset, -VW / 2 + inset, VL - 2 * inset, VW - 2 * inset);
      }
      // heading mark (front of the vehicle)
      ctx.fillStyle = v.loaded ? col : 'rgba(255,255,255,0.9)';
      const hm = Math.min(VL, VW) * 0.32;
      ctx.beginPath();
      ctx.moveTo(VL / 2, 0);
      ctx.lineTo(VL / 2 - hm * 1.3, hm);
      ctx.lineTo(VL / 2 - hm * 1.3, -hm);
      ctx.closePath();
      ctx.fill();
      if (st === 'offline') {
        ctx.setLineDash([3 * dpr, 2 * dpr]);
        ctx.lineWidth = 1.5 * dpr;
        ctx.strokeStyle = '#000';
        const g = 2.5 * dpr;
        const w = Math.max(VL, v.loaded ? LL : 0), h = Math.max(VW, v.loaded ? LW : 0);
        ctx.strokeRect(-w / 2 - g, -h / 2 - g, w + 2 * g, h + 2 * g);
        ctx.setLineDash([]);
      } else if (st === 'fault') {
        ctx.lineWidth = 1.5 * dpr;
        ctx.strokeStyle = '#7a0010';
        ctx.strokeRect(-VL / 2, -VW / 2, VL, VW);
      }
      ctx.restore();
      if (selected !== null && str(v.name) === selected) sel = { px: px, py: py, v: v };
    }

    // labels: greedy de-cluttering – the selected vehicle, then faults/offline, then the rest;
    // a label that would overlap one already placed is left out (the table lists every vehicle)
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    const fontPx = Math.round(10 * dpr);
    const font = fontPx + 'px system-ui, sans-serif';
    ctx.font = font;
    const lift = Math.max(VL, VW, LL) / 2 + 2 * dpr;
    const order = [];
    for (let i = 0; i < vehicles.length; i++) {
      const v = vehicles[i];
      const name = str(v.name);
      const st = stateOf(v);
      order.push({ v: v, name: name, prio: name === selected ? 0 : (st === 'fault' || st === 'offline') ? 1 : 2 });
    }
    order.sort((a, b) => a.prio - b.prio);
    const placed = [];
    for (let i = 0; i < order.length; i++) {
      const o = order[i];
      const lx = X(num(o.v.x)), ly = Y(num(o.v.y)) - lift;
      const w = labelWidth(o.name, font) + 4 * dpr;
      const r0 = lx - w / 2, r1 = lx + w / 2, t0 = ly - fontPx - 1 * dpr, t1 = ly;
      let clash = false;
      for (let k = 0; k < placed.length; k++) {
        const p = placed[k];
        if (r0 < p[2] && r1 > p[0] && t0 < p[3] && t1 > p[1]) { clash = true; break; }
      }
      if (clash && o.prio > 0) continue;
      placed.push([r0, t0, r1, t1]);
      ctx.globalAlpha = o.v.in_service === false ? 0.55 : 1;
      labelText(ctx, o.name, lx, ly, o.prio === 1 ? '#8a0f1a' : '#1b2430', font);
    }
    ctx.globalAlpha = 1;

    if (sel) {
      ctx.strokeStyle = '#f0b429';
      ctx.lineWidth = 3 * dpr;
      ctx.beginPath();
      ctx.arc(sel.px, sel.py, Math.max(VL, LL) * 0.85 + 4 * dpr, 0, Math.PI * 2);
      ctx.stroke();
    }
  }

  const labelWidths = new Map();
  function labelWidth(text, font) {
    const key = font + '|' + text;
    let w = labelWidths.get(key);
    if (w === undefined) {
      ctx.font = font;
      w = ctx.measureText(text).width;
      if (labelWidths.size > 5000) labelWidths.clear();
      labelWidths.set(key, w);
    }
    return w;
  }

  function pickVehicle(ev) {
    if (!view || !latest || !Array.isArray(latest.vehicles)) return null;
    const r = canvas.getBoundingClientRect();
    const px = (ev.clientX - r.left) * dpr, py = (ev.clientY - r.top) * dpr;
    let best = null, bestD = Math.max(14 * dpr, map.vehicle.length * view.s);
    latest.vehicles.forEach((v) => {
      const d = Math.hypot(X(num(v.x)) - px, Y(num(v.y)) - py);
      if (d < bestD) { bestD = d; best = str(v.name); }
    });
    return best;
  }

  canvas.addEventListener('click', (ev) => {
    const name = pickVehicle(ev);
    select(name);
    if (name && vehicleRows.has(name)) vehicleRows.get(name).tr.scrollIntoView({ block: 'nearest' });
  });
  canvas.addEventListener('mousemove', (ev) => {
    const name = pickVehicle(ev);
    canvas.style.cursor = name ? 'pointer' : 'crosshair';
  });

  function select(name) {
    if (selected !== null && vehicleRows.has(selected)) vehicleRows.get(selected).tr.classList.remove('selected');
    selected = (name === selected) ? null : name;
    if (selected !== null && vehicleRows.has(selected)) vehicleRows.get(selected).tr.classList.add('selected');
    updateSelectedInfo();
    scheduleDraw();
  }

  function updateSelectedInfo() {
    const info = $('selected-info');
    if (!info) return;
    const v = (selected !== null && latest && Array.isArray(latest.vehicles))
      ? latest.vehicles.find((x) => str(x.name) === selected) : null;
    if (!v) { info.hidden = true; return; }
    info.hidden = false;
    const parts = [
      str(v.name),
      stateOf(v) + (v.in_service === false ? ' (out of service)' : ''),
      'mission ' + (num(v.mission, -1) >= 0 ? v.mission : '–'),
      v.loaded ? 'loaded ' + str(v.pallet_type) : 'empty',
      fmt(v.x, 1) + ', ' + fmt(v.y, 1) + ' m'
    ];
    setText(info, parts.join(' · '));
  }

  if (window.ResizeObserver) new ResizeObserver(resizeCanvas).observe(box);
  window.addEventListener('resize', resizeCanvas);
  resizeCanvas();

  // ------------------------------------------------------------------ header + metrics
  const metricCells = {};
  document.querySelectorAll('#metrics td[data-metric]').forEach((td) => { metricCells[td.dataset.metric] = td; });
  let lastLoadingSig = null;

  function setMetric(key, text, bad) {
    const td = metricCells[key];
    if (!td) return;
    setText(td, text);
    td.classList.toggle('bad', !!bad);
  }

  function updateHeader(st) {
    const m = st.metrics || {};
    setText($('time'), fmtClock(st.time_s));
    const done = num(m.pallets), ordered = num(m.pallets_ordered);
    setText($('pallets-done'), done);
    setText($('pallets-ordered'), ordered);
    const pct = ordered > 0 ? Math.min(100, 100 * done / ordered) : 0;
    const fill = $('pallet-progress-fill');
    const w = pct.toFixed(1) + '%';
    if (fill.style.width !== w) fill.style.width = w;
    const bar = $('pallet-progress');
    setAttr(bar, 'aria-valuemax', ordered);
    setAttr(bar, 'aria-valuenow', done);
    $('complete').hidden = !m.complete;
  }

  function updateMetrics(st) {
    const m = st.metrics || {};
    setMetric('distance', fmt(m.distance_m, 1) + ' m');
    setMetric('time', fmtClock(m.time_s) + '  (' + fmt(m.time_s, 1) + ' s)');
    const und = num(m.pallets_undeliverable);
    setMetric('pallets', num(m.pallets) + ' / ' + num(m.pallets_ordered) + (und > 0 ? '  (' + und + ' undeliverable)' : ''), und > 0);
    setMetric('idle', fmt(m.idle_pct, 1) + ' %');
    setMetric('waiting', fmt(m.waiting_pct, 1) + ' %');
    setMetric('deadlocks', num(m.deadlocks), num(m.deadlocks) > 0);
    setMetric('collisions', num(m.collisions), num(m.collisions) > 0);
    setMetric('violations', num(m.order_violations), num(m.order_violations) > 0);
    setMetric('lb', fmt(m.lb_s, 1) + ' s');
    setMetric('lbt', fmt(m.lb_tight_s, 1) + ' s');
    const lbt = Number(m.lb_tight_s), t = Number(m.time_s);
    // A makespan against its bound: meaningful once the order is complete, not of the time so far.
    setMetric('ratio', (m.complete && Number.isFinite(lbt) && lbt > 0 && Number.isFinite(t))
      ? (t / lbt).toFixed(2) + ' ×' : '– (when complete)');
    const ms = st.missions || {};
    setMetric('missions', 'pending ' + num(ms.pending) + ' · active ' + num(ms.active) + ' · done ' + num(ms.done) +
      ' · undeliverable ' + num(ms.undeliverable), num(ms.undeliverable) > 0);
    const loading = Array.isArray(m.loading) ? m.loading.map(str) : [];
    const sig = JSON.stringify(loading);
    if (sig !== lastLoadingSig) {
      lastLoadingSig = sig;
      const td = metricCells.loading;
      td.textContent = '';
      if (!loading.length) td.textContent = '–';
      else {
        const ul = el('ul', 'loading-list');
        loading.forEach((l) => ul.appendChild(el('li', null, l)));
        td.appendChild(ul);
      }
    }
  }

  // ------------------------------------------------------------------ vehicles table
  const vehicleBody = document.querySelector('#vehicles tbody');
  const vehicleRows = new Map();   // name -> row record

  // The distance cell changes on every frame for every moving vehicle; writing it for rows that are scrolled
  // out of sight only costs layout time. Rows report their visibility; hidden ones catch up when they appear.
  // (Attributes, state, mission, load and the service button are always kept current.)
  const rowObserver = window.IntersectionObserver ? new IntersectionObserver((entries) => {
    entries.forEach((e) => {
      const row = e.target.__row;
      if (!row) return;
      row.visible = e.isIntersecting;
      if (row.visible && row.lastV) setText(row.dist, fmt(row.lastV.distance_m, 1) + ' m');
    });
  }, { root: null, rootMargin: '100px 0px' }) : null;

  function makeVehicleRow(name) {
    const tr = el('tr');
    tr.dataset.name = name;
    const tdName = el('td');
    const nameWrap = el('span', 'vname');
    const dot = el('span', 'vdot');
    dot.style.background = vehicleColor(name);
    nameWrap.appendChild(dot);
    nameWrap.appendChild(el('span', null, name));
    tdName.appendChild(nameWrap);
    const oos = el('span', 'oos-tag', 'out of service');
    oos.hidden = true;
    tdName.appendChild(oos);
    const tdState = el('td');
    const stateTag = el('span', 'state');
    tdState.appendChild(stateTag);
    const tdMission = el('td', 'num');
    const tdLoad = el('td');
    const tdDist = el('td', 'num');
    const tdBtn = el('td');
    const btn = el('button', 'service-toggle', 'Out of service');
    btn.type = 'button';
    const err = el('span', 'service-err');
    tdBtn.appendChild(btn);
    tdBtn.appendChild(err);
    [tdName, tdState, tdMission, tdLoad, tdDist, tdBtn].forEach((td) => tr.appendChild(td));
    const row = { tr: tr, stateTag: stateTag, oos: oos, mission: tdMission, load: tdLoad, dist: tdDist,
                  btn: btn, err: err, last: {}, inService: true, busy: false, visible: !rowObserver, lastV: null };
    tr.__row = row;
    if (rowObserver) rowObserver.observe(tr);
    btn.addEventListener('click', (ev) => { ev.stopPropagation(); toggleService(name, row); });
    tr.addEventListener('click', () => select(name));
    return row;
  }

  function updateVehicleRow(row, v) {
    const tr = row.tr;
    const st = stateOf(v);
    setAttr(tr, 'data-state', str(v.state) || st);
    setAttr(tr, 'data-x', num(v.x).toFixed(2));
    setAttr(tr, 'data-y', num(v.y).toFixed(2));
    const last = row.last;
    if (last.state !== st) {
      last.state = st;
      row.stateTag.className = 'state state-' + st;
      row.stateTag.textContent = st;
    }
    const inService = v.in_service !== false;
    if (last.inService !== inService) {
      last.inService = inService;
      row.inService = inService;
      row.oos.hidden = inService;
      tr.classList.toggle('oos', !inService);
      tr.setAttribute('data-in-service', String(inService));
      row.btn.textContent = inService ? 'Out of service' : 'Back in service';
      row.btn.classList.toggle('to-back', !inService);
      row.btn.setAttribute('aria-label', (inService ? 'Take out of service: ' : 'Put back in service: ') + str(v.name));
    }
    const mission = num(v.mission, -1);
    setText(row.mission, mission >= 0 ? mission : '–');
    const loadKey = v.loaded ? 'L:' + str(v.pallet_type) : 'E';
    if (last.load !== loadKey) {
      last.load = loadKey;
      row.load.textContent = '';
      if (v.loaded) {
        const c = chip(str(v.pallet_type));
        c.title = 'loaded, pallet type ' + str(v.pallet_type);
        row.load.appendChild(c);
        row.load.appendChild(el('span', 'visually-hidden', ' loaded'));
      } else {
        row.load.appendChild(el('span', 'hint', 'empty'));
      }
    }
    row.lastV = v;
    if (row.visible) setText(row.dist, fmt(v.distance_m, 1) + ' m');
  }

  function updateVehicles(st) {
    const vehicles = Array.isArray(st.vehicles) ? st.vehicles : [];
    const seen = new Set();
    let changed = false;
    const counts = {};
    for (let i = 0; i < vehicles.length; i++) {
      const v = vehicles[i];
      const name = str(v.name);
      if (seen.has(name)) continue;
      seen.add(name);
      let row = vehicleRows.get(name);
      if (!row) {
        row = makeVehicleRow(name);
        vehicleRows.set(name, row);
        changed = true;
        if (name === selected) row.tr.classList.add('selected');
      }
      updateVehicleRow(row, v);
      const s = stateOf(v);
      counts[s] = (counts[s] || 0) + 1;
      if (v.in_service === false) counts.oos = (counts.oos || 0) + 1;
    }
    vehicleRows.forEach((row, name) => {
      if (!seen.has(name)) {
        if (rowObserver) rowObserver.unobserve(row.tr);
        row.tr.remove();
        vehicleRows.delete(name);
        changed = true;
      }
    });
    if (changed) {   // membership changed: (re)order rows by name, moving existing nodes
      const names = Array.from(vehicleRows.keys()).sort((a, b) => a.localeCompare(b, undefined, { numeric: true }));
      const frag = document.createDocumentFragment();
      names.forEach((n) => frag.appendChild(vehicleRows.get(n).tr));
      vehicleBody.appendChild(frag);
    }
    const parts = [vehicles.length + ' total'];
    KNOWN_STATES.forEach((k) => { if (counts[k]) parts.push(counts[k] + ' ' + k); });
    if (counts.oos) parts.push(counts.oos + ' out of service');
    setText($('vehicle-summary'), parts.join(' · '));
  }

  async function toggleService(name, row) {
    if (row.busy) return;
    const want = !row.inService;
    row.busy = true;
    row.btn.disabled = true;
    row.err.textContent = '';
    const msg = $('service-msg');
    try {
      const res = await fetch(withToken('api/vehicles/' + encodeURIComponent(name) + '/service'), {
        method: 'POST',
        headers: { 'Content-Type': 'application/json', 'Accept': 'application/json' },
        body: JSON.stringify({ in_service: want })
      });
      let body = null;
      try { body = await res.json(); } catch (e) { body = null; }
      if (res.ok && body && body.ok !== false) {
        msg.hidden = true;
        msg.textContent = '';
      } else {
        const reason = (body && (body.reason || body.error)) || ('HTTP ' + res.status + ' ' + res.statusText);
        row.err.textContent = reason;
        msg.textContent = name + ': ' + reason;
        msg.hidden = false;
      }
    } catch (e) {
      const reason = 'request failed (' + (e && e.message ? e.message : 'network error') + ')';
      row.err.textContent = reason;
      msg.textContent = name + ': ' + reason;
      msg.hidden = false;
    } finally {
      row.busy = false;
      row.btn.disabled = false;
    }
  }

  // ------------------------------------------------------------------ stations
  const stationBody = document.querySelector('#stations tbody');
  const stationRows = new Map();

  function updateStations(st) {
    const stations = Array.isArray(st.stations) ? st.stations : [];
    const seen = new Set();
    let order = [];
    stations.forEach((s) => {
      const name = str(s.name);
      if (seen.has(name)) return;
      seen.add(name);
      order.push(name);
      let row = stationRows.get(name);
      if (!row) {
        const tr = el('tr');
        tr.dataset.station = name;
        const cells = [el('td', null, name), el('td'), el('td', 'num'), el('td', 'num'), el('td', 'num')];
        cells.forEach((c) => tr.appendChild(c));
        row = { tr: tr, type: cells[1], stock: cells[2], picked: cells[3], pending: cells[4], lastType: null };
        stationRows.set(name, row);
        stationBody.appendChild(tr);
      }
      setAttr(row.tr, 'data-stock', num(s.stock));
      const t = str(s.pallet_type);
      if (row.lastType !== t) { row.lastType = t; row.type.textContent = ''; row.type.appendChild(chip(t)); }
      setText(row.stock, num(s.stock));
      row.stock.classList.toggle('bad', num(s.stock) <= 0);
      setText(row.picked, num(s.picked));
      setText(row.pending, num(s.pending));
    });
    stationRows.forEach((row, name) => { if (!seen.has(name)) { row.tr.remove(); stationRows.delete(name); } });
    // keep the server's order
    order.forEach((n, i) => {
      const tr = stationRows.get(n).tr;
      if (stationBody.children[i] !== tr) stationBody.insertBefore(tr, stationBody.children[i] || null);
    });
  }

  // ------------------------------------------------------------------ trucks
  const truckBox = $('trucks');
  const truckCards = new Map();

  function buildTruckBody(card, t) {
    const body = card.body;
    body.textContent = '';
    const loaded = num(t.loaded), ordered = num(t.ordered);
    const head = el('div', 'truck-head');
    head.appendChild(el('span', 'truck-name', str(t.name)));
    const node = map && map.nodesById.get(t.node);
    if (node && str(node.name) && str(node.name) !== str(t.name)) head.appendChild(el('span', 'hint', 'at ' + str(node.name)));
    head.appendChild(el('span', 'truck-count', loaded + ' / ' + ordered));
    body.appendChild(head);
    const bar = el('div', 'bar');
    bar.setAttribute('role', 'progressbar');
    bar.setAttribute('aria-label', str(t.name) + ' loaded');
    bar.setAttribute('aria-valuemin', '0');
    bar.setAttribute('aria-valuemax', String(ordered));
    bar.setAttribute('aria-valuenow', String(loaded));
    const fill = el('div', 'bar-fill');
    fill.style.width = (ordered > 0 ? Math.min(100, 100 * loaded / ordered) : 0).toFixed(1) + '%';
    bar.appendChild(fill);
    body.appendChild(bar);
    card.root.classList.toggle('done', ordered > 0 && loaded >= ordered);

    const dl = el('dl');
    const row = (label, content) => {
      dl.appendChild(el('dt', null, label));
      const dd = el('dd');
      if (typeof content === 'string') dd.textContent = content; else dd.appendChild(content);
      dl.appendChild(dd);
      return dd;
    };
    row('Loading', str(t.loading) || '–');

    // what is loaded, grouped by stop (in loading order)
    const pallets = Array.isArray(t.pallets) ? t.pallets : [];
    const loadedFrag = document.createDocumentFragment();
    if (!pallets.length) loadedFrag.appendChild(el('span', 'hint', 'nothing yet'));
    const groups = [];
    pallets.forEach((p) => {
      const stop = str(p.stop);
      let g = groups.find((x) => x.stop === stop);
      if (!g) { g = { stop: stop, types: [] }; groups.push(g); }
      g.types.push(str(p.type));
    });
    groups.forEach((g) => {
      const span = el('span', 'stopgrp');
      span.appendChild(el('span', 'stopno', 'stop ' + g.stop + ':'));
      g.types.forEach((ty) => span.appendChild(chip(ty)));
      loadedFrag.appendChild(span);
    });
    row('Loaded', loadedFrag);

    const next = Array.isArray(t.next) ? t.next : [];
    const nextFrag = document.createDocumentFragment();
    if (!next.length) nextFrag.appendChild(el('span', 'hint', '–'));
    next.forEach((n) => {
      const span = el('span', 'stopgrp');
      span.appendChild(chip(str(n.type)));
      const mission = num(n.mission, -1);
      span.appendChild(el('span', 'stopno', 'stop ' + str(n.stop) + (mission >= 0 ? ', mission ' + mission : '')));
      nextFrag.appendChild(span);
    });
    row('Next', nextFrag);

    const viol = num(t.order_violations);
    const vd = row('Violations', String(viol));
    vd.className = viol > 0 ? 'bad' : 'viol-0';
    body.appendChild(dl);

    const visits = Array.isArray(t.visits) ? t.visits : [];
    if (visits.length) {
      const table = el('table', 'grid visits');
      const thead = el('thead');
      const htr = el('tr');
      ['Visit (order)', 'State', 'Loaded', 'Undeliverable'].forEach((h, i) => {
        const th = el('th', i >= 2 ? 'num' : null, h);
        th.scope = 'col';
        htr.appendChild(th);
      });
      thead.appendChild(htr);
      table.appendChild(thead);
      const tb = el('tbody');
      visits.forEach((vi) => {
        const tr = el('tr');
        tr.appendChild(el('td', null, str(vi.source)));
        const vs = str(vi.state);
        tr.appendChild(el('td', 'vstate' + (['waiting', 'loading', 'left'].indexOf(vs) >= 0 ? ' vstate-' + vs : ''), vs));
        tr.appendChild(el('td', 'num', num(vi.loaded) + ' / ' + num(vi.pallets)));
        const u = num(vi.undeliverable);
        tr.appendChild(el('td', 'num' + (u > 0 ? ' bad' : ''), u));
        tb.appendChild(tr);
      });
      table.appendChild(tb);
      body.appendChild(table);
    }
  }

  function updateTrucks(st) {
    const trucks = Array.isArray(st.trucks) ? st.trucks : [];
    const seen = new Set();
    const order = [];
    trucks.forEach((t) => {
      const name = str(t.name);
      if (seen.has(name)) return;
      seen.add(name);
      order.push(name);
      let card = truckCards.get(name);
      if (!card) {
        const root = el('div', 'truck');
        root.dataset.truck = name;
        card = { root: root, body: root, sig: null };
        truckCards.set(name, card);
      }
      setAttr(card.root, 'data-loaded', num(t.loaded));
      setAttr(card.root, 'data-ordered', num(t.ordered));
      card.root.classList.toggle('has-violations', num(t.order_violations) > 0);
      const sig = JSON.stringify(t) + '|' + (map ? map.revision : '');
      if (sig !== card.sig) { card.sig = sig; buildTruckBody(card, t); }
    });
    truckCards.forEach((card, name) => { if (!seen.has(name)) { card.root.remove(); truckCards.delete(name); } });
    const empty = truckBox.querySelector('.empty');
    if (order.length && empty) empty.remove();
    if (!order.length && !empty) truckBox.appendChild(el('p', 'empty', 'No trucks yet.'));
    order.forEach((n, i) => {
      const root = truckCards.get(n).root;
      if (truckBox.children[i] !== root) truckBox.insertBefore(root, truckBox.children[i] || null);
    });
  }

  // ------------------------------------------------------------------ alarms
  const alarmList = $('alarms');
  let alarmSig = null;

  function updateAlarms(st) {
    const alarms = Array.isArray(st.alarms) ? st.alarms : [];
    const lastA = alarms.length ? alarms[alarms.length - 1] : null;
    const firstA = alarms.length ? alarms[0] : null;
    const sig = alarms.length + '|' + (lastA ? JSON.stringify(lastA) : '') + '|' + (firstA ? JSON.stringify(firstA) : '');
    if (sig === alarmSig) return;
    alarmSig = sig;
    const frag = document.createDocumentFragment();
    let severe = 0;
    for (let i = alarms.length - 1; i >= 0; i--) {      // newest first
      const a = alarms[i] || {};
      const kind = str(a.kind);
      if (SEVERE_ALARMS.has(kind)) severe++;
      const li = el('li');
      li.dataset.kind = kind;
      li.appendChild(el('span', 'atime', fmtClock(a.time_s)));
      li.appendChild(el('span', 'tag tag-' + (ALARM_KINDS.indexOf(kind) >= 0 ? kind : 'other'), kind || 'alarm'));
      li.appendChild(el('span', 'atext', str(a.text)));
      if (a.vehicle) li.title = 'vehicle ' + str(a.vehicle);
      frag.appendChild(li);
    }
    alarmList.textContent = '';
    alarmList.appendChild(frag);
    $('alarms-empty').hidden = alarms.length > 0;
    setText($('alarm-count-n'), alarms.length);
    const ac = $('alarm-count');
    ac.classList.toggle('alert', severe > 0);
    ac.title = alarms.length + ' alarms' + (severe ? ', ' + severe + ' needing attention (fault, offline, refused, undeliverable, collision)' : '');
  }

  // ------------------------------------------------------------------ state frames
  function applyState(st) {
    latest = st;
    if (needMap()) requestMap();
    updateHeader(st);
    updateMetrics(st);
    updateVehicles(st);
    updateStations(st);
    updateTrucks(st);
    updateAlarms(st);
    updateSelectedInfo();
    frames++;
    document.body.dataset.frames = String(frames);
    scheduleDraw();
  }

  function onMessage(data) {
    let msg;
    try { msg = JSON.parse(data); } catch (e) { return; }
    if (!msg || typeof msg !== 'object') return;
    if (msg.type !== undefined && msg.type !== 'state') return;
    try {
      applyState(msg);
    } catch (e) {
      if (window.console) console.warn('warehouse_web: could not apply state frame', e);
    }
  }

  // ------------------------------------------------------------------ WebSocket
  let ws = null;
  let retryTimer = null;
  const badge = $('conn');

  function setBadge(kind) {
    badge.className = 'badge badge-' + kind;
    badge.textContent = kind;
    badge.title = kind === 'disconnected' ? 'No live connection to the server; retrying every 2 s' :
      (kind === 'connected' ? 'Live data' : 'Connecting to the server');
  }

  function setConnected(flag) {
    document.body.dataset.connected = flag ? 'true' : 'false';
    setBadge(flag ? 'connected' : 'disconnected');
  }

  function scheduleRetry() {
    if (retryTimer) return;
    retryTimer = setTimeout(() => { retryTimer = null; connect(); }, 2000);
  }

  function connect() {
    let sock;
    try {
      sock = new WebSocket(wsUrl());
    } catch (e) {
      setConnected(false);
      scheduleRetry();
      return;
    }
    ws = sock;
    sock.onopen = () => { if (sock === ws) setConnected(true); };
    sock.onmessage = (ev) => { if (sock === ws && typeof ev.data === 'string') onMessage(ev.data); };
    sock.onerror = () => {
      if (sock !== ws) return;
      setConnected(false);
      try { sock.close(); } catch (e) { /* already closing */ }
    };
    sock.onclose = () => {
      if (sock !== ws) return;
      ws = null;
      setConnected(false);
      scheduleRetry();
    };
  }

  // ------------------------------------------------------------------ order entry
  const orderTruck = $('order-truck');
  const stopBody = document.querySelector('#order-stops tbody');
  const orderXml = $('order-xml');
  const orderResult = $('order-result');
  let rowSeq = 0;
  let lastGeneratedXml = '';

  function fillSelect(sel, values, emptyText) {
    const keep = sel.value;
    sel.textContent = '';
    if (!values.length) {
      const o = el('option', null, emptyText);
      o.value = '';
      sel.appendChild(o);
      return;
    }
    values.forEach((v) => { const o = el('option', null, v); o.value = v; sel.appendChild(o); });
    if (keep && values.indexOf(keep) >= 0) sel.value = keep;
    else if (keep) {      // keep a value the map no longer has, visibly marked
      const o = el('option', null, keep + ' (not in map)');
      o.value = keep;
      sel.appendChild(o);
      sel.value = keep;
    }
  }

  function refreshOrderChoices() {
    if (!map) return;
    fillSelect(orderTruck, map.trucks, 'no trucks in the map');
    stopBody.querySelectorAll('select').forEach((s) => fillSelect(s, map.palletTypes, 'no pallet types'));
    if (!stopBody.children.length) addStopRow();
    // a map refresh must not throw away XML the operator has edited by hand
    if (orderXml.value === lastGeneratedXml || !orderXml.value.trim()) writeXml();
  }

  function addStopRow(stop) {
    const id = ++rowSeq;
    const tr = el('tr');
    const mk = (labelText, control) => {
      const td = el('td');
      const lab = el('label', 'visually-hidden', labelText + ', row ' + id);
      control.id = 'order-' + control.dataset.role + '-' + id;
      lab.htmlFor = control.id;
      td.appendChild(lab);
      td.appendChild(control);
      tr.appendChild(td);
    };
    const stopIn = el('input');
    stopIn.type = 'number'; stopIn.min = '1'; stopIn.step = '1';
    stopIn.dataset.role = 'stop';
    let defStop = stop;
    if (defStop === undefined) {
      const prev = stopBody.querySelectorAll('input[data-role="stop"]');
      defStop = prev.length ? (parseInt(prev[prev.length - 1].value, 10) || 1) : 1;
    }
    stopIn.value = String(defStop);
    mk('Stop number', stopIn);
    const typeSel = el('select');
    typeSel.dataset.role = 'type';
    fillSelect(typeSel, map ? map.palletTypes : [], 'no pallet types');
    mk('Pallet type', typeSel);
    const qty = el('input');
    qty.type = 'number'; qty.min = '1'; qty.step = '1'; qty.value = '1';
    qty.dataset.role = 'qty';
    mk('Quantity', qty);
    const tdRm = el('td');
    const rm = el('button', 'btn-remove', '×');
    rm.type = 'button';
    rm.title = 'Remove this row';
    rm.setAttribute('aria-label', 'Remove row ' + id);
    rm.addEventListener('click', () => { tr.remove(); writeXml(); });
    tdRm.appendChild(rm);
    tr.appendChild(tdRm);
    stopBody.appendChild(tr);
    return tr;
  }

  function xmlAttr(s) {
    return String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;')
      .replace(/"/g, '&quot;').replace(/'/g, '&apos;')
      .replace(/\t/g, '&#9;').replace(/\n/g, '&#10;').replace(/\r/g, '&#13;');
  }

  function buildXml() {
    const stops = new Map();
    stopBody.querySelectorAll('tr').forEach((tr) => {
      const stop = parseInt(tr.querySelector('[data-role="stop"]').value, 10);
      const type = tr.querySelector('[data-role="type"]').value;
      const q = parseInt(tr.querySelector('[data-role="qty"]').value, 10);
      if (!(stop >= 1) || !(q >= 1) || !type) return;
      if (!stops.has(stop)) stops.set(stop, []);
      stops.get(stop).push({ type: type, q: q });
    });
    const ids = Array.from(stops.keys()).sort((a, b) => a - b);
    let x = '<truckOrder truck="' + xmlAttr(orderTruck.value) + '">\n';
    ids.forEach((id) => {
      x += '  <stop id="' + id + '">\n';
      stops.get(id).forEach((p) => { x += '    <pallet type="' + xmlAttr(p.type) + '" quantity="' + p.q + '"/>\n'; });
      x += '  </stop>\n';
    });
    x += '</truckOrder>\n';
    return x;
  }

  function writeXml() {
    lastGeneratedXml = buildXml();
    orderXml.value = lastGeneratedXml;
  }

  orderTruck.addEventListener('change', writeXml);
  stopBody.addEventListener('input', writeXml);
  stopBody.addEventListener('change', writeXml);
  $('order-add-row').addEventListener('click', () => {
    const tr = addStopRow();
    writeXml();
    const f = tr.querySelector('select');
    if (f) f.focus();
  });

  function showOrderResult(kind, text) {
    orderResult.className = 'order-result ' + kind;
    orderResult.textContent = text;
  }

  $('order-form').addEventListener('submit', async (ev) => {
    ev.preventDefault();
    const text = orderXml.value;
    const submit = $('order-submit');
    if (!text.trim()) { showOrderResult('refused', 'Refused: the order is empty.'); return; }
    submit.disabled = true;
    orderResult.className = 'order-result';
    orderResult.textContent = 'Sending…';
    try {
      const res = await fetch(withToken('api/order'), {
        method: 'POST',
        headers: { 'Content-Type': 'application/xml', 'Accept': 'application/json' },
        body: text
      });
      let body = null;
      try { body = await res.json(); } catch (e) { body = null; }
      if (res.ok && body && body.accepted === true) {
        const ids = Array.isArray(body.missions) ? body.missions : [];
        showOrderResult('accepted', 'Accepted' + (ids.length ? ' – missions ' + ids.join(', ') : ' – no missions created'));
      } else if (body && body.accepted === false) {
        showOrderResult('refused', 'Refused: ' + (str(body.reason) || 'no reason given'));
      } else {
        const reason = (body && (body.error || body.reason)) || res.statusText || 'unexpected answer';
        showOrderResult('refused', 'Error ' + res.status + ': ' + reason);
      }
    } catch (e) {
      showOrderResult('refused', 'Error: could not reach the server (' + (e && e.message ? e.message : 'network error') + ')');
    } finally {
      submit.disabled = false;
    }
  });

  // ------------------------------------------------------------------ start
  addStopRow(1);
  writeXml();
  setBadge('connecting');
  requestMap();
  connect();
})();
