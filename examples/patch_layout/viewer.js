// The interactive view of the patch_layout tool's HTML report: the cut mesh coloured by
// cell type (face patches light, one shade each; fillets blue; node patches red), rotated
// and zoomed with the mouse (three.js OrbitControls); a click on a cell highlights it and
// shows its type, area, faces, radius and neighbours. Reads the global `layout` the page
// defines:
//   layout.positions  x, y, z of every vertex
//   layout.triangles  three vertex indices per face
//   layout.face_cell  the cell of every face
//   layout.cells      per cell {type: 0 face patch, 1 fillet, 2 node patch, area, faces,
//                     radius (null if none), neighbours: [cell indices]}
// With the address ending in #selftest, the page renders once, counts the drawn pixels,
// clicks the middle of the face patch that faces the camera most, and writes what it saw
// into attributes of <body> (data-drawn-pixels, data-aimed-cell, data-selected-cell), so
// that a headless browser can check the page.
(function () {
  'use strict';
  const typeNames = ['face patch', 'fillet', 'node patch'];
  const view = document.getElementById('view');
  const info = document.getElementById('info');
  const width = view.clientWidth || 800, height = view.clientHeight || 600;

  // one copy of the corners per face: flat shading and a colour per face
  const nf = layout.triangles.length / 3;
  const position = new Float32Array(9 * nf);
  for (let f = 0; f < nf; ++f)
    for (let k = 0; k < 3; ++k) {
      const v = layout.triangles[3 * f + k];
      for (let c = 0; c < 3; ++c) position[9 * f + 3 * k + c] = layout.positions[3 * v + c];
    }
  const baseColour = layout.cells.map(function (cell, i) {
    if (cell.type === 1) return [0.16, 0.35, 0.86];
    if (cell.type === 2) return [0.90, 0.24, 0.16];
    const hue = (i * 0.618033988749895) % 1; // golden-ratio hues: neighbours differ
    const c = new THREE.Color().setHSL(hue, 0.35, 0.82);
    return [c.r, c.g, c.b];
  });
  const colour = new Float32Array(9 * nf);
  function paintCell(cell, rgb) {
    for (let f = 0; f < nf; ++f)
      if (layout.face_cell[f] === cell)
        for (let k = 0; k < 3; ++k) colour.set(rgb, 9 * f + 3 * k);
  }
  for (let f = 0; f < nf; ++f)
    for (let k = 0; k < 3; ++k) colour.set(baseColour[layout.face_cell[f]], 9 * f + 3 * k);

  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(position, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colour, 3));
  geometry.computeVertexNormals();
  geometry.computeBoundingSphere();
  const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
  const mesh = new THREE.Mesh(geometry, material);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(mesh);
  scene.add(new THREE.AmbientLight(0xffffff, 0.45));
  const sphere = geometry.boundingSphere;
  const camera = new THREE.PerspectiveCamera(35, width / height, sphere.radius * 0.01, sphere.radius * 100);
  const direction = new THREE.Vector3(1, -0.8, 0.6).normalize();
  camera.position.copy(sphere.center).addScaledVector(direction, sphere.radius / Math.sin(17 * Math.PI / 180));
  camera.up.set(0, 0, 1);
  camera.lookAt(sphere.center);
  const light = new THREE.DirectionalLight(0xffffff, 0.7);
  camera.add(light); // the light follows the view
  light.position.set(0.3, 0.5, 1);
  scene.add(camera);

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  view.appendChild(renderer.domElement);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);
  controls.update();
  function render() { renderer.render(scene, camera); }
  controls.addEventListener('change', render);

  // selection: a click (not a drag) on a cell
  let selected = -1;
  function describe(cell) {
    const c = layout.cells[cell];
    const rows = [
      ['cell', String(cell)],
      ['type', typeNames[c.type]],
      ['area', c.area.toPrecision(6)],
      ['faces', String(c.faces)],
      ['radius', c.radius === null ? '-' : c.radius.toPrecision(4)],
      ['neighbours', String(c.neighbours.length)]
    ];
    let html = '<table>';
    for (const r of rows) html += '<tr><th>' + r[0] + '</th><td>' + r[1] + '</td></tr>';
    html += '</table><ul class="neighbours">';
    for (const n of c.neighbours)
      html += '<li><a href="#" data-cell="' + n + '">' + n + ': ' + typeNames[layout.cells[n].type] + '</a></li>';
    info.innerHTML = html + '</ul>';
    for (const a of info.querySelectorAll('a[data-cell]'))
      a.addEventListener('click', function (e) { e.preventDefault(); select(Number(a.dataset.cell)); });
  }
  function select(cell) {
    if (selected >= 0) paintCell(selected, baseColour[selected]);
    selected = cell;
    if (cell >= 0) { paintCell(cell, [1.0, 0.85, 0.1]); describe(cell); }
    else info.textContent = 'Click a cell to see what it is.';
    geometry.attributes.color.needsUpdate = true;
    document.body.setAttribute('data-selected-cell', String(cell));
    render();
  }
  const raycaster = new THREE.Raycaster();
  function cellAt(clientX, clientY) {
    const rect = renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObject(mesh)[0];
    return hit ? layout.face_cell[hit.faceIndex] : -1;
  }
  let down = null;
  renderer.domElement.addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
  renderer.domElement.addEventListener('click', function (e) {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return; // a drag rotated the view
    select(cellAt(e.clientX, e.clientY));
  });

  render();
  info.textContent = 'Click a cell to see what it is.';

  if (window.location.hash === '#selftest') {
    // the pixels that are not background
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let drawn = 0;
    for (let i = 0; i < pixels.length; i += 4)
      if (pixels[i] < 250 || pixels[i + 1] < 250 || pixels[i + 2] < 250) ++drawn;
    document.body.setAttribute('data-drawn-pixels', String(drawn));
    // the face of a face patch nearest the middle of the face patch that faces the camera most
    const toCamera = new THREE.Vector3();
    let best = -1, bestScore = -Infinity;
    const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3(), n = new THREE.Vector3(), m = new THREE.Vector3();
    const sums = layout.cells.map(function () { return { centre: new THREE.Vector3(), normal: new THREE.Vector3(), area: 0 }; });
    for (let f = 0; f < nf; ++f) {
      a.fromArray(position, 9 * f); b.fromArray(position, 9 * f + 3); c.fromArray(position, 9 * f + 6);
      n.subVectors(b, a).cross(m.subVectors(c, a));
      const s = sums[layout.face_cell[f]], area = n.length() / 2;
      s.normal.add(n);
      s.centre.addScaledVector(m.copy(a).add(b).add(c).divideScalar(3), area);
      s.area += area;
    }
    for (let i = 0; i < sums.length; ++i) {
      if (layout.cells[i].type !== 0 || sums[i].area === 0) continue;
      sums[i].centre.divideScalar(sums[i].area);
      const score = sums[i].normal.clone().normalize().dot(toCamera.subVectors(camera.position, sums[i].centre).normalize());
      if (score > bestScore) { bestScore = score; best = i; }
    }
    let aim = -1, nearest = Infinity;
    for (let f = 0; f < nf && best >= 0; ++f) {
      if (layout.face_cell[f] !== best) continue;
      a.fromArray(position, 9 * f); b.fromArray(position, 9 * f + 3); c.fromArray(position, 9 * f + 6);
      const d = m.copy(a).add(b).add(c).divideScalar(3).distanceTo(sums[best].centre);
      if (d < nearest) { nearest = d; aim = f; }
    }
    document.body.setAttribute('data-aimed-cell', String(best));
    if (aim >= 0) {
      a.fromArray(position, 9 * aim); b.fromArray(position, 9 * aim + 3); c.fromArray(position, 9 * aim + 6);
      const p = m.copy(a).add(b).add(c).divideScalar(3).project(camera);
      const rect = renderer.domElement.getBoundingClientRect();
      const x = rect.left + (p.x + 1) / 2 * rect.width, y = rect.top + (1 - p.y) / 2 * rect.height;
      const options = { clientX: x, clientY: y, bubbles: true };
      renderer.domElement.dispatchEvent(new PointerEvent('pointerdown', options));
      renderer.domElement.dispatchEvent(new MouseEvent('click', options));
    }
  }
})();
