// SPDX-License-Identifier: BSD-3-Clause
// Collision primitives of ompl_manip (model/Geometry.h) as three.js geometries, in the shape's own frame.

/** Box centred with full side lengths `size`; sphere of `radius`; cylinder of `radius` and `length` along z. */
export function buildGeometry(THREE, g) {
  switch (g.shape) {
    case 'box':
      return new THREE.BoxGeometry(g.size[0], g.size[1], g.size[2]);
    case 'sphere':
      return new THREE.SphereGeometry(g.radius, 32, 16);
    case 'cylinder': {
      // three's cylinder lies along y; ompl_manip's (and URDF's) along z.
      const c = new THREE.CylinderGeometry(g.radius, g.radius, g.length, 32);
      c.rotateX(Math.PI / 2);
      return c;
    }
    default:
      throw new Error(`ompl_manip replay: unknown shape '${g.shape}' (${g.label})`);
  }
}

/** Colour of a body by kind ("robot", "gripper", "object", "scene"). */
export function bodyColor(kind) {
  switch (kind) {
    case 'robot': return 0x8e9cb0;
    case 'gripper': return 0x4f5d75;
    case 'object': return 0xf28e2b;
    case 'scene': return 0xc8b99e;
    default: return 0x999999;
  }
}
