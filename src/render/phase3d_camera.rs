//! The orbit camera of the 3-D phase view (glam): it circles the unit box
//! the curve is drawn in, turned by dragging (yaw, pitch) and moved in and
//! out by scrolling (distance), always looking at the box's centre.

use glam::{Mat4, Vec2, Vec3};

/// Vertical field of view (radians).
const FOV_Y: f32 = 0.7;
/// Closest and farthest the camera goes (the box has half-size 1).
pub const MIN_DISTANCE: f32 = 2.5;
pub const MAX_DISTANCE: f32 = 12.0;
/// Short of straight up or down, where "up" would flip.
pub const MAX_PITCH: f32 = 1.45;
/// Radians per dragged point, and the zoom per scrolled point.
const ORBIT_PER_POINT: f32 = 0.01;
const ZOOM_PER_POINT: f32 = 0.002;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    pub yaw: f32,
    pub pitch: f32,
    pub distance: f32,
}

impl Default for OrbitCamera {
    /// Turned so that all three axes read (as the paper's Fig. 14a).
    fn default() -> Self {
        Self {
            yaw: 0.6,
            pitch: 0.35,
            distance: 5.0,
        }
    }
}

impl OrbitCamera {
    /// Where the camera is: on the sphere of radius `distance`.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.distance * Vec3::new(cp * sy, sp, cp * cy)
    }

    /// World to clip space (wgpu depth 0..1) for a viewport of `aspect`
    /// (width / height).
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 1e-3 {
            aspect
        } else {
            1.0
        };
        Mat4::perspective_rh(FOV_Y, aspect, 0.1, 100.0)
            * Mat4::look_at_rh(self.eye(), Vec3::ZERO, Vec3::Y)
    }

    /// Normalised device coordinates of `p` (x right, y up, -1..1 across
    /// the viewport); None behind the camera.
    pub fn project(&self, p: Vec3, aspect: f32) -> Option<Vec2> {
        let c = self.clip_from_world(aspect) * p.extend(1.0);
        (c.w > 1e-6).then(|| Vec2::new(c.x / c.w, c.y / c.w))
    }

    /// A drag of (dx, dy) points: right turns the box right, down tilts
    /// the view down onto it; the pitch stops short of the poles.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.yaw = (self.yaw - dx * ORBIT_PER_POINT).rem_euclid(std::f32::consts::TAU);
        self.pitch = (self.pitch + dy * ORBIT_PER_POINT).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// A scroll of `points` (positive: away from the user, zooms in).
    pub fn zoom(&mut self, points: f32) {
        if !points.is_finite() {
            return;
        }
        self.distance =
            (self.distance * (-points * ZOOM_PER_POINT).exp()).clamp(MIN_DISTANCE, MAX_DISTANCE);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(yaw: f32, pitch: f32) -> OrbitCamera {
        OrbitCamera {
            yaw,
            pitch,
            distance: 5.0,
        }
    }

    /// The eye stays on the sphere of radius `distance`, whatever the angles.
    #[test]
    fn eye_on_the_sphere() {
        for (y, p) in [(0.0, 0.0), (1.0, 0.3), (4.0, -1.2), (6.0, 1.45)] {
            let e = at(y, p).eye();
            assert!((e.length() - 5.0).abs() < 1e-5, "{e}");
        }
    }

    /// Looking down -z (yaw 0, pitch 0): the centre projects to the middle,
    /// +x to the right, +y up; turned a quarter (yaw pi/2, the eye on +x),
    /// +x projects to the middle and +z to the left.
    #[test]
    fn axes_project_where_expected() {
        let c = at(0.0, 0.0);
        let o = c.project(Vec3::ZERO, 1.0).unwrap();
        assert!(o.length() < 1e-6, "{o}");
        let x = c.project(Vec3::X, 1.0).unwrap();
        assert!(x.x > 0.1 && x.y.abs() < 1e-6, "{x}");
        let y = c.project(Vec3::Y, 1.0).unwrap();
        assert!(y.y > 0.1 && y.x.abs() < 1e-6, "{y}");
        let q = at(std::f32::consts::FRAC_PI_2, 0.0);
        let x = q.project(Vec3::X, 1.0).unwrap();
        assert!(x.length() < 1e-5, "{x}");
        let z = q.project(Vec3::Z, 1.0).unwrap();
        assert!(z.x < -0.1 && z.y.abs() < 1e-5, "{z}");
        // A wide viewport squeezes x by the aspect.
        let wide = c.project(Vec3::X, 2.0).unwrap();
        assert!((wide.x - 0.5 * x_of(&c)).abs() < 1e-5);
    }

    fn x_of(c: &OrbitCamera) -> f32 {
        c.project(Vec3::X, 1.0).unwrap().x
    }

    /// The whole box [-1, 1]^3 is on screen from the default view and from
    /// the farthest one, so the curve opens in full (zooming in crops it).
    #[test]
    fn the_box_fits() {
        for distance in [OrbitCamera::default().distance, MAX_DISTANCE] {
            let c = OrbitCamera {
                distance,
                ..OrbitCamera::default()
            };
            for i in 0..8 {
                let s = |b: i32| if i & b != 0 { 1.0 } else { -1.0 };
                let p = c.project(Vec3::new(s(1), s(2), s(4)), 1.0).unwrap();
                assert!(p.x.abs() < 1.0 && p.y.abs() < 1.0, "{p} at {distance}");
            }
        }
    }

    /// Dragging turns by 0.01 rad a point, the pitch stops at the poles;
    /// scrolling in brings the camera closer (the box looks larger) down
    /// to the closest distance; NaN input changes nothing.
    #[test]
    fn orbit_and_zoom_limits() {
        let mut c = at(1.0, 0.0);
        c.orbit(10.0, 20.0);
        assert!((c.yaw - 0.9).abs() < 1e-5 && (c.pitch - 0.2).abs() < 1e-5);
        c.orbit(0.0, 1e6);
        assert_eq!(c.pitch, MAX_PITCH);
        c.orbit(0.0, -1e6);
        assert_eq!(c.pitch, -MAX_PITCH);
        let mut z = OrbitCamera::default();
        let before = z.project(Vec3::X, 1.0).unwrap() - z.project(Vec3::ZERO, 1.0).unwrap();
        z.zoom(100.0);
        assert!(z.distance < OrbitCamera::default().distance);
        let after = z.project(Vec3::X, 1.0).unwrap() - z.project(Vec3::ZERO, 1.0).unwrap();
        assert!(after.length() > before.length());
        z.zoom(1e9);
        assert_eq!(z.distance, MIN_DISTANCE);
        z.zoom(-1e9);
        assert_eq!(z.distance, MAX_DISTANCE);
        let keep = z;
        z.zoom(f32::NAN);
        z.orbit(f32::NAN, 1.0);
        assert_eq!(z, keep);
    }
}
