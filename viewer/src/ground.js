// The ground under a run, as analysis/view.py describes it: the flat plane
// z = 0 with a 0.5 m grid, or a surface sampled on a regular grid of heights
// (up, [m]; row i at y = y0 + i·dy, column j at x = x0 + j·dx) drawn as a
// shaded mesh between the samples (a height map on its own samples).
import * as THREE from 'three';

const GROUND_COLOUR = 0xd9cfb8;
const FLAT_COLOUR = 0xd8cfb9;  // GROUND_COLOUR as the scene's lights shade a level plane

function flatGround(extent) {
  const group = new THREE.Group();
  const size = Math.ceil(Math.max(extent.x_max - extent.x_min, extent.y_max - extent.y_min));
  // Unlit: a plane's shade is uniform anyway, and lighting every pixel of
  // it costs a software renderer a sixth of its frame rate.
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(size, size),
    new THREE.MeshBasicMaterial({ color: FLAT_COLOUR }));
  plane.rotation.x = -Math.PI / 2;
  // World (x, y) → scene (x, z).
  plane.position.set((extent.x_min + extent.x_max) / 2, 0, (extent.y_min + extent.y_max) / 2);
  group.add(plane);
  const grid = new THREE.GridHelper(size, 2 * size, 0x9a927f, 0xb9b09b);
  grid.position.set(plane.position.x, 0.002, plane.position.z);
  group.add(grid);
  return group;
}

function sampledGround(grid, lines) {
  const { nx, ny, x0, y0, dx, dy, values } = grid;
  const positions = new Float32Array(3 * nx * ny);
  for (let i = 0; i < ny; ++i) {
    for (let j = 0; j < nx; ++j) {
      positions.set([x0 + j * dx, values[i * nx + j], y0 + i * dy], 3 * (i * nx + j));
    }
  }
  const index = [];
  for (let i = 0; i + 1 < ny; ++i) {
    for (let j = 0; j + 1 < nx; ++j) {
      const a = i * nx + j, b = a + 1, c = a + nx, d = c + 1;
      index.push(a, c, b, b, c, d);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
    color: GROUND_COLOUR, side: THREE.DoubleSide, flatShading: false }));
  const group = new THREE.Group();
  group.add(mesh);
  // A height map's own cells as a faint wire (a sampled step or slope has
  // none: its samples are only the drawing's).
  if (lines) {
    group.add(new THREE.LineSegments(new THREE.WireframeGeometry(geometry),
      new THREE.LineBasicMaterial({ color: 0xa89f8a, transparent: true, opacity: 0.3 })));
  }
  return group;
}

export function buildGround(ground) {
  return ground.grid ? sampledGround(ground.grid, ground.type === 'height_map')
    : flatGround(ground.extent);
}

// The drawn surface's height (up) under a world point, bilinear between the
// samples as the mesh is drawn (flat: 0).
export function groundHeight(ground, x, y) {
  if (!ground.grid) return 0;
  const { nx, ny, x0, y0, dx, dy, values } = ground.grid;
  const u = Math.min(Math.max((x - x0) / dx, 0), nx - 1);
  const v = Math.min(Math.max((y - y0) / dy, 0), ny - 1);
  const j = Math.min(Math.floor(u), nx - 2), i = Math.min(Math.floor(v), ny - 2);
  const fu = u - j, fv = v - i;
  const h = (ii, jj) => values[ii * nx + jj];
  return (1 - fv) * ((1 - fu) * h(i, j) + fu * h(i, j + 1)) +
    fv * ((1 - fu) * h(i + 1, j) + fu * h(i + 1, j + 1));
}
