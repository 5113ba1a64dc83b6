// The solar view's camera (web/solar3d.mjs), apart from any canvas: an orthographic projection of
// heliocentric ecliptic coordinates (au) onto the screen (CSS px, y down), turned by yaw about
// the ecliptic pole and tilted by pitch (0: seen from the north pole, π/2: edge-on), and the
// date's advance while playing. Tested in Node (tests/node/web-solarcamera.test.mjs).

/** yaw, pitch: radians. */
export function createCamera(yaw = -0.6, pitch = 1.0) {
  const cam = {
    yaw, pitch,
    scale: 0,   // CSS px per au; 0 until the first frame() sizes it
    /** Turns to (y, p), the pitch kept within 0 … π. */
    turn(y, p) { cam.yaw = y; cam.pitch = Math.min(Math.PI, Math.max(0, p)); },
    /** Zooms by f, within 2 … 2000 px per au. */
    zoom(f) { cam.scale = Math.min(2000, Math.max(2, cam.scale * f)); },
    /** The projection for a w × h canvas, the Sun at its middle: { sx(x, y), sy(x, y, z), cx, cy }.
     *  The first frame sizes the scale: Jupiter's orbit across the width (the tilt squashes it
     *  vertically); on a narrow screen no less than 70 px per au, so the Earth's and Halley's
     *  inner orbits stay apart. */
    frame(w, h) {
      if (!cam.scale) cam.scale = Math.max(70, Math.min(w / 2 / 5.5, h / 2 / 3.4));
      const s = cam.scale, cosY = Math.cos(cam.yaw), sinY = Math.sin(cam.yaw), cosP = Math.cos(cam.pitch), sinP = Math.sin(cam.pitch), cx = w / 2, cy = h / 2;
      return {
        cx, cy,
        sx: (x, y) => cx + s * (x * cosY - y * sinY),
        sy: (x, y, z) => cy - s * ((x * sinY + y * cosY) * cosP + z * sinP),
      };
    },
  };
  return cam;
}

/** The date while playing: `speed` days per second for `dtMs` ms (at most 100 ms a frame, so a
 *  stalled tab does not leap), stopped at `end`: { jd, ended }. */
export function advance(jd, speed, dtMs, end) {
  const t = jd + (speed * Math.min(100, dtMs)) / 1000;
  return t > end ? { jd: end, ended: true } : { jd: t, ended: false };
}
