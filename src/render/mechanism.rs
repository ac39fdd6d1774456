//! The geometry of the paper's Fig. 1 for one state of the reduced model.
//!
//! The belt (drive 1) runs under the body (2) at speed v; the main spring
//! (3, k1) holds the body to the frame on the right; the secondary spring
//! (6, k2) links the body to the lower arm of the right-angled lever (5),
//! which turns on its pin (7) and carries the striker (4) on its upper arm;
//! the dashpot (8, c2) couples the lower arm to the frame on the left.
//! The body moves by x1 and the lever's arms (of equal length) move their
//! ends by x2, horizontally (lower arm) and vertically (upper arm), both
//! magnified by [`MechanismInput::magnification`] so that millimetres show.
//!
//! With impacts on, the body carries an anvil (a plate on an arm) above
//! the striker, placed where the striker is when x2 - x1 equals the gap:
//! the visible space between striker and plate is the magnified gap g, the
//! plate flashes at an impact and stays red while the two are held in contact.

use glam::Vec2;

use crate::model::State;
use crate::sim::Mode;

use super::shape::{rgb, Rgba, Shape};

/// What one frame of the mechanism needs: a copy, not a reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MechanismInput {
    pub x: State,
    pub mode: Mode,
    /// Belt speed (m/s) and time (s): the belt's stripes move by v t.
    pub v: f64,
    pub t: f64,
    pub magnification: f64,
    /// Whether the striker subsystem is simulated (drawn greyed if not).
    pub striker: bool,
    /// The impact effect's gap and state, when it is on.
    pub impact: Option<ImpactView>,
}

/// What the mechanism shows of the impacts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactView {
    /// delta (m).
    pub gap: f64,
    /// 1 at an impact, fading to 0 (the flash).
    pub flash: f32,
    /// Striker and body held together (contact mode).
    pub contact: bool,
}

/// The shapes of one frame and where the labels go (world coordinates).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MechanismFrame {
    pub shapes: Vec<Shape>,
    pub labels: Vec<(Vec2, &'static str)>,
}

const BELT_TOP: f32 = 0.0;
const BELT_HEIGHT: f32 = 0.22;
const BELT_HALF_LENGTH: f32 = 1.95;
const STRIPE_SPACING: f32 = 0.2;
const BODY_SIZE: Vec2 = Vec2::new(0.6, 0.42);
const BODY_REST_X: f32 = 0.55;
const WALL_RIGHT: f32 = 1.95;
const WALL_LEFT: f32 = -2.0;
const PIN: Vec2 = Vec2::new(-0.75, 1.0);
const ARM: f32 = 0.7;
const SPRING_Y: f32 = 0.22;
const DASHPOT_FRACTION: f32 = 0.55;

const INK: Rgba = rgb(40, 44, 52);
const STEEL: Rgba = rgb(150, 156, 168);
const FRAME: Rgba = rgb(110, 100, 90);
const BELT: Rgba = rgb(64, 68, 76);
const STRIPE: Rgba = rgb(200, 200, 190);
const SPRING1: Rgba = rgb(40, 150, 90);
const SPRING2: Rgba = rgb(170, 90, 190);
const LEVER: Rgba = rgb(90, 110, 140);
const STRIKER: Rgba = rgb(200, 170, 60);
const ANVIL: Rgba = rgb(120, 126, 140);
const CONTACT: Rgba = rgb(225, 60, 50);
const FLASH: Rgba = rgb(255, 250, 200);
/// The striker's drawn size.
const STRIKER_SIZE: Vec2 = Vec2::new(0.26, 0.2);
const ANVIL_SIZE: Vec2 = Vec2::new(0.34, 0.06);

/// Body colour per mode (the palette's, see [`crate::theme::mode`]).
pub fn mode_colour(mode: Mode) -> Rgba {
    let [r, g, b] = crate::theme::mode(mode);
    rgb(r, g, b)
}

impl MechanismFrame {
    /// Builds the frame for `input`, reusing this frame's allocations.
    pub fn build(&mut self, input: &MechanismInput) {
        self.shapes.clear();
        self.labels.clear();
        let mag = if input.magnification.is_finite() {
            input.magnification
        } else {
            1.0
        };
        let d1 = finite((input.x[0] * mag) as f32).clamp(-0.8, 0.8);
        let d2 = finite((input.x[2] * mag) as f32).clamp(-0.85 * ARM, 0.85 * ARM);
        self.frame_and_belt(input);
        let body_c = Vec2::new(BODY_REST_X + d1, BELT_TOP + 0.01 + BODY_SIZE.y * 0.5);
        // Main spring k1: body's right side to the right wall.
        let k1_a = Vec2::new(body_c.x + BODY_SIZE.x * 0.5, SPRING_Y);
        self.coil(k1_a, Vec2::new(WALL_RIGHT, SPRING_Y), 12, 0.07, SPRING1);
        self.labels.push((
            Vec2::new((k1_a.x + WALL_RIGHT) * 0.5, SPRING_Y + 0.14),
            "k1",
        ));
        // The lever: lower arm down from the pin, upper arm to the right.
        let s = d2 / ARM;
        let c = (1.0 - s * s).sqrt();
        let lower = PIN + Vec2::new(ARM * s, -ARM * c);
        let upper = PIN + Vec2::new(ARM * c, ARM * s);
        let faded = |col: Rgba| {
            if input.striker {
                col
            } else {
                [col[0], col[1], col[2], 0.35]
            }
        };
        // Dashpot c2: from the lower arm to the left wall.
        let dash_at = PIN + (lower - PIN) * DASHPOT_FRACTION;
        self.dashpot(Vec2::new(WALL_LEFT, dash_at.y), dash_at, faded(STEEL));
        self.labels.push((Vec2::new(-1.45, dash_at.y + 0.14), "c2"));
        // Secondary spring k2: lower arm end to the body's left side.
        let k2_b = Vec2::new(body_c.x - BODY_SIZE.x * 0.5, SPRING_Y);
        self.coil(lower, k2_b, 10, 0.06, faded(SPRING2));
        self.labels
            .push((Vec2::new((lower.x + k2_b.x) * 0.5, SPRING_Y + 0.13), "k2"));
        // Bracket holding the pin on the frame.
        self.shapes.push(Shape::segment(
            Vec2::new(WALL_LEFT, PIN.y),
            PIN,
            0.05,
            FRAME,
        ));
        self.shapes
            .push(Shape::segment(PIN, lower, 0.07, faded(LEVER)));
        self.shapes
            .push(Shape::segment(PIN, upper, 0.07, faded(LEVER)));
        self.shapes.push(Shape::disc(PIN, 0.06, STEEL, 0.015, INK));
        self.labels.push((PIN + Vec2::new(-0.12, 0.12), "pin"));
        if let Some(imp) = input.impact {
            self.anvil(&imp, d1, mag, upper, body_c);
        }
        // Striker m2 at the upper end.
        let striker = Shape::rect(upper, STRIKER_SIZE, 0.04, faded(STRIKER), 0.015, INK);
        self.shapes.push(striker);
        self.labels.push((upper + Vec2::new(0.0, 0.2), "m2"));
        // The body m1, coloured by mode.
        let body = Shape::rect(body_c, BODY_SIZE, 0.05, mode_colour(input.mode), 0.018, INK);
        self.shapes.push(body);
        self.labels.push((body_c, "m1"));
    }

    /// The body's anvil above the striker at x2 = x1 + gap (magnified like
    /// x2), on an arm from the body; flash and contact colour it.
    fn anvil(&mut self, imp: &ImpactView, d1: f32, mag: f64, striker: Vec2, body_c: Vec2) {
        let reach = finite(d1 + (imp.gap * mag) as f32).clamp(-0.85 * ARM, 0.95 * ARM);
        let s = reach / ARM;
        let y = PIN.y + ARM * s + 0.5 * (STRIKER_SIZE.y + ANVIL_SIZE.y);
        let at = Vec2::new(striker.x, y);
        let flash = finite(imp.flash).clamp(0.0, 1.0);
        let base = if imp.contact { CONTACT } else { ANVIL };
        let fill: Rgba = std::array::from_fn(|k| base[k] + (FLASH[k] - base[k]) * flash);
        let corner = Vec2::new(
            body_c.x - 0.5 * BODY_SIZE.x + 0.05,
            body_c.y + 0.5 * BODY_SIZE.y,
        );
        let elbow = Vec2::new(corner.x, at.y + 0.02);
        self.shapes
            .push(Shape::segment(corner, elbow, 0.035, ANVIL));
        self.shapes.push(Shape::segment(
            elbow,
            at + Vec2::new(0.5 * ANVIL_SIZE.x, 0.0),
            0.035,
            ANVIL,
        ));
        self.shapes
            .push(Shape::rect(at, ANVIL_SIZE, 0.01, fill, 0.012, INK));
        if flash > 0.0 {
            let hit = at - Vec2::new(0.0, 0.5 * ANVIL_SIZE.y);
            let glow = [FLASH[0], FLASH[1], FLASH[2], 0.8 * flash];
            self.shapes
                .push(Shape::disc(hit, 0.05 + 0.1 * flash, glow, 0.0, glow));
        }
        self.labels.push((at + Vec2::new(0.32, 0.0), "gap"));
    }

    fn frame_and_belt(&mut self, input: &MechanismInput) {
        // Walls with hatching.
        for (x, dir) in [(WALL_LEFT, -1.0f32), (WALL_RIGHT, 1.0)] {
            let wall = Shape::rect(
                Vec2::new(x, 0.82),
                Vec2::new(0.05, 1.55),
                0.0,
                FRAME,
                0.0,
                FRAME,
            );
            self.shapes.push(wall);
            for k in 0..10 {
                let y = 0.12 + 0.15 * k as f32;
                let a = Vec2::new(x, y);
                self.shapes.push(Shape::segment(
                    a,
                    a + Vec2::new(0.1 * dir, 0.08),
                    0.012,
                    FRAME,
                ));
            }
        }
        // Belt and rollers.
        let belt_c = Vec2::new(0.0, BELT_TOP - BELT_HEIGHT * 0.5);
        let belt_size = Vec2::new(2.0 * BELT_HALF_LENGTH, BELT_HEIGHT);
        let r = BELT_HEIGHT * 0.5;
        self.shapes.push(Shape::rect(
            belt_c,
            belt_size + Vec2::new(2.0 * r, 0.0),
            r,
            BELT,
            0.0,
            BELT,
        ));
        // The belt runs towards -x (the body sticks with x1' = -v).
        let travel = (input.v * input.t).rem_euclid(f64::from(STRIPE_SPACING)) as f32;
        let stripe_len = BELT_HEIGHT * 0.6;
        let mut x = -BELT_HALF_LENGTH + STRIPE_SPACING - travel;
        while x < BELT_HALF_LENGTH - 0.05 {
            let top = Vec2::new(x + 0.04, belt_c.y + stripe_len * 0.5);
            let bottom = Vec2::new(x - 0.04, belt_c.y - stripe_len * 0.5);
            self.shapes.push(Shape::segment(bottom, top, 0.025, STRIPE));
            x += STRIPE_SPACING;
        }
        let angle = -(input.v * input.t / f64::from(r)).rem_euclid(std::f64::consts::TAU) as f32;
        for cx in [-BELT_HALF_LENGTH, BELT_HALF_LENGTH] {
            let c = Vec2::new(cx, belt_c.y);
            self.shapes.push(Shape::disc(c, r * 0.8, STEEL, 0.012, INK));
            let spoke = Vec2::new(angle.cos(), angle.sin()) * r * 0.65;
            self.shapes
                .push(Shape::segment(c - spoke, c + spoke, 0.02, INK));
        }
        self.labels
            .push((Vec2::new(-1.2, BELT_TOP - BELT_HEIGHT - 0.1), "belt  <- v"));
    }

    /// A helical spring drawn as a zig-zag with straight leads.
    fn coil(&mut self, a: Vec2, b: Vec2, turns: usize, amplitude: f32, colour: Rgba) {
        let d = b - a;
        let len = d.length().max(1e-4);
        let t = d / len;
        let n = Vec2::new(-t.y, t.x);
        let lead = (0.12 * len).min(0.08);
        let p0 = a + t * lead;
        let p1 = b - t * lead;
        self.shapes.push(Shape::segment(a, p0, 0.022, colour));
        self.shapes.push(Shape::segment(p1, b, 0.022, colour));
        let mut prev = p0;
        let segments = 2 * turns;
        for i in 0..segments {
            let f = (i as f32 + 0.5) / segments as f32;
            let side = if i % 2 == 0 { 1.0 } else { -1.0 };
            let p = p0 + (p1 - p0) * f + n * amplitude * side;
            self.shapes.push(Shape::segment(prev, p, 0.018, colour));
            prev = p;
        }
        self.shapes.push(Shape::segment(prev, p1, 0.018, colour));
    }

    /// A dashpot: cylinder fixed at `wall`, piston rod to `rod_end`.
    fn dashpot(&mut self, wall: Vec2, rod_end: Vec2, colour: Rgba) {
        let cyl_start = wall + Vec2::new(0.05, 0.0);
        let cyl_len = 0.5;
        let h = 0.09;
        let cyl_end = cyl_start + Vec2::new(cyl_len, 0.0);
        self.shapes
            .push(Shape::segment(wall, cyl_start, 0.022, colour));
        self.shapes.push(Shape::segment(
            cyl_start - Vec2::Y * h,
            cyl_start + Vec2::Y * h,
            0.02,
            colour,
        ));
        self.shapes.push(Shape::segment(
            cyl_start + Vec2::Y * h,
            cyl_end + Vec2::Y * h,
            0.02,
            colour,
        ));
        self.shapes.push(Shape::segment(
            cyl_start - Vec2::Y * h,
            cyl_end - Vec2::Y * h,
            0.02,
            colour,
        ));
        let piston_x = (rod_end.x - 0.55).clamp(cyl_start.x + 0.08, cyl_end.x - 0.05);
        let piston = Vec2::new(piston_x, wall.y);
        self.shapes.push(Shape::segment(
            piston - Vec2::Y * (h - 0.025),
            piston + Vec2::Y * (h - 0.025),
            0.03,
            colour,
        ));
        self.shapes
            .push(Shape::segment(piston, rod_end, 0.02, colour));
    }
}

fn finite(v: f32) -> f32 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(x1: f64, x2: f64) -> MechanismInput {
        MechanismInput {
            x: [x1, -1.0, x2, 0.0],
            mode: Mode::Stick,
            v: 1.0,
            t: 0.3,
            magnification: 10.0,
            striker: true,
            impact: None,
        }
    }

    /// The anvil's plate sits the magnified gap above the striker's top:
    /// at x2 - x1 = gap they touch, and a flash or a contact recolours it.
    #[test]
    fn anvil_marks_the_gap() {
        let plate = |x1: f64, x2: f64, flash: f32, contact: bool| {
            let mut f = MechanismFrame::default();
            let mut i = input(x1, x2);
            i.impact = Some(ImpactView {
                gap: 0.01,
                flash,
                contact,
            });
            f.build(&i);
            let striker = f.shapes[f.shapes.len() - 2];
            let plate = f
                .shapes
                .iter()
                .find(|s| (s.half_size[0] - 0.5 * ANVIL_SIZE.x).abs() < 1e-6)
                .copied()
                .unwrap();
            let space =
                (plate.center[1] - plate.half_size[1]) - (striker.center[1] + striker.half_size[1]);
            (space, plate.fill)
        };
        let (touch, calm) = plate(0.002, 0.012, 0.0, false);
        assert!(touch.abs() < 1e-4, "touching: {touch}");
        let (open, _) = plate(0.002, 0.007, 0.0, false);
        assert!(open > 0.03, "half the gap open: {open}");
        let (_, flashed) = plate(0.002, 0.012, 1.0, false);
        let (_, held) = plate(0.002, 0.012, 0.0, true);
        assert_ne!(calm, flashed);
        assert_ne!(calm, held);
    }

    /// The body moves by the magnified x1 (it is the shape labelled m1).
    #[test]
    fn body_follows_x1() {
        let mut f = MechanismFrame::default();
        f.build(&input(0.0, 0.0));
        let at_rest = f.shapes.last().unwrap().center[0];
        f.build(&input(0.01, 0.0));
        let moved = f.shapes.last().unwrap().center[0];
        assert!(
            ((moved - at_rest) - 0.1).abs() < 1e-5,
            "{at_rest} -> {moved}"
        );
    }

    /// The lever is rigid and right-angled: both arm ends stay at the arm
    /// length from the pin and the striker rises by the magnified x2.
    #[test]
    fn lever_is_rigid() {
        let mut f = MechanismFrame::default();
        f.build(&input(0.0, 0.02));
        let striker = f.shapes[f.shapes.len() - 2].center;
        let p = Vec2::from(striker) - PIN;
        assert!((p.length() - ARM).abs() < 1e-5);
        assert!((p.y - 0.2).abs() < 1e-5);
    }

    /// Non-finite states draw something finite instead of NaN geometry.
    #[test]
    fn nan_state_is_drawn_finite() {
        let mut f = MechanismFrame::default();
        f.build(&input(f64::NAN, f64::INFINITY));
        assert!(f
            .shapes
            .iter()
            .all(|s| s.center.iter().all(|c| c.is_finite())));
    }
}
