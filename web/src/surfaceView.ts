// The bone surface: shaded, adjustable opacity, one indexed BufferGeometry.
import * as THREE from "three";
import type { SurfaceBuffer } from "./api";

export class SurfaceView {
  readonly object: THREE.Mesh;
  private material = new THREE.MeshLambertMaterial({
    color: 0xe9dcc0, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false,
  });

  constructor(scene: THREE.Scene) {
    this.object = new THREE.Mesh(new THREE.BufferGeometry(), this.material);
    this.object.renderOrder = 2;
    scene.add(this.object);
  }

  set(surface: SurfaceBuffer): void {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(surface.points, 3));
    g.setIndex(new THREE.BufferAttribute(surface.triangles, 1));
    g.computeVertexNormals();
    this.object.geometry.dispose();
    this.object.geometry = g;
  }

  setOpacity(o: number): void {
    this.material.opacity = o;
    this.material.depthWrite = o >= 0.99;
    this.object.visible = o > 0.001;
  }

  bounds(): THREE.Box3 { this.object.geometry.computeBoundingBox(); return this.object.geometry.boundingBox ?? new THREE.Box3(); }
}
