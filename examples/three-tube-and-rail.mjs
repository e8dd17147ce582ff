// arcpace in a three.js scene, without a renderer (it runs in Node): a tube along a Catmull-Rom path and a
// camera that rides it at constant speed, looking ahead. The package check runs this file in a scratch project
// that installed the packed arcpace and three, and checks what it prints.
//   node examples/three-tube-and-rail.mjs      (after npm run build, from the repository)
import { catmullRom } from 'arcpace';
import { ArcpaceCurve, fromThree } from 'arcpace/three';
import { CatmullRomCurve3, PerspectiveCamera, TubeGeometry, Vector3 } from 'three';

// A track through five keyframes, exactly as three's own CatmullRomCurve3 would draw it.
const keys = [[0, 0, 0], [4, 1, 0], [8, 0, 2], [12, 2, 2], [14, 6, 1]];
const threeCurve = new CatmullRomCurve3(keys.map(([x, y, z]) => new Vector3(x, y, z)));
const rail = new ArcpaceCurve(fromThree(threeCurve));

// The tube: 200 rings, on rotation-minimizing frames (no twist where the track's bend changes side).
const tube = new TubeGeometry(rail, 200, 0.2, 12, false);

// The camera rail: 10 seconds end to end at constant speed, looking along the track.
const camera = new PerspectiveCamera(60, 16 / 9, 0.1, 100);
const seconds = 10, fps = 30;
let slowest = Infinity, fastest = 0;
const last = new Vector3();
for (let frame = 0; frame <= seconds * fps; frame++) {
  const u = frame / (seconds * fps);
  rail.getPointAt(u, camera.position);
  camera.lookAt(camera.position.clone().add(rail.getTangentAt(u)));
  if (frame > 0) {
    const speed = camera.position.distanceTo(last) * fps;
    slowest = Math.min(slowest, speed);
    fastest = Math.max(fastest, speed);
  }
  last.copy(camera.position);
}

// The same track length three finds with its 200 chords, and arcpace's exact one.
console.log(`tube vertices ${tube.attributes.position.count}`);
console.log(`length exact ${rail.getLength().toFixed(6)}, three's 200 chords ${threeCurve.getLength().toFixed(6)}`);
console.log(`camera speed ${slowest.toFixed(4)} to ${fastest.toFixed(4)} units/s`);
// fromThree's curve is three's: the largest distance between the two at 41 equal steps of three's parameter.
const mine = catmullRom(keys, { alpha: 0.5, ends: 'reflect' }), n = keys.length - 1;
let gap = 0;
for (let i = 0; i <= 40; i++) {
  const t = i / 40, at = Math.min(n - 1, Math.floor(t * n));
  gap = Math.max(gap, threeCurve.getPoint(t).distanceTo(new Vector3(...mine.point(at, t * n - at))));
}
console.log(`largest distance from three's CatmullRomCurve3 ${gap.toExponential(1)}`);
