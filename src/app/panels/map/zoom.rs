//! Box zoom on a plot: the drag gesture that draws the box, and the zoom
//! history (back, forward and reset, as a browser's). The map and the
//! diagram panels share both.

use egui_plot::{PlotPoints, PlotTransform, Polygon};

/// A drag shorter than this (points, either way) is a click, not a box.
pub const MIN_BOX: f32 = 6.0;

/// A box in (v, mu) as the plot shows it (edges, not cell centres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewBox {
    pub v: (f64, f64),
    pub mu: (f64, f64),
}

impl ViewBox {
    /// The box spanned by two corners, if it is a box (finite, not flat).
    pub fn from_corners(a: [f64; 2], b: [f64; 2]) -> Option<Self> {
        let v = (a[0].min(b[0]), a[0].max(b[0]));
        let mu = (a[1].min(b[1]), a[1].max(b[1]));
        let ok = |(lo, hi): (f64, f64)| lo.is_finite() && hi.is_finite() && hi - lo > 1e-9;
        (ok(v) && ok(mu)).then_some(Self { v, mu })
    }
}

/// Views visited: `None` is the panel's own extent (the scene's map, the
/// diagram's range). `B` is the panel's box type.
#[derive(Debug, Clone)]
pub struct ZoomHistory<B = ViewBox> {
    views: Vec<Option<B>>,
    at: usize,
}

impl<B> Default for ZoomHistory<B> {
    fn default() -> Self {
        Self {
            views: vec![None],
            at: 0,
        }
    }
}

impl<B: Copy + PartialEq> ZoomHistory<B> {
    /// The view shown (None: the panel's own extent).
    pub fn current(&self) -> Option<B> {
        self.views.get(self.at).copied().flatten()
    }
    /// Goes to `view`, dropping the views one could go forward to.
    pub fn push(&mut self, view: Option<B>) {
        if view == self.current() {
            return;
        }
        self.views.truncate(self.at + 1);
        self.views.push(view);
        self.at = self.views.len() - 1;
    }
    /// Back to the panel's own extent (itself a step back can undo).
    pub fn reset(&mut self) {
        self.push(None);
    }
    pub fn can_back(&self) -> bool {
        self.at > 0
    }
    pub fn can_forward(&self) -> bool {
        self.at + 1 < self.views.len()
    }
    pub fn back(&mut self) {
        self.at = self.at.saturating_sub(1);
    }
    pub fn forward(&mut self) {
        if self.can_forward() {
            self.at += 1;
        }
    }
    /// The back, forward and reset buttons, each enabled when it can act.
    pub fn buttons(&mut self, ui: &mut egui::Ui) {
        if ui
            .add_enabled(self.can_back(), egui::Button::new("< back"))
            .clicked()
        {
            self.back();
        }
        if ui
            .add_enabled(self.can_forward(), egui::Button::new("forward >"))
            .clicked()
        {
            self.forward();
        }
        if ui
            .add_enabled(self.current().is_some(), egui::Button::new("reset"))
            .clicked()
        {
            self.reset();
        }
    }
    /// How many views there are and which one is shown.
    pub fn position(&self) -> (usize, usize) {
        (self.at, self.views.len())
    }
}

/// What the pointer did on a plot this frame, in plot coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gesture {
    /// A click, or a drag shorter than [`MIN_BOX`] either way.
    Click([f64; 2]),
    /// A box dragged from one corner to the other.
    Box([f64; 2], [f64; 2]),
}

/// The box-zoom gesture: where the box being dragged started and where it
/// is now (screen).
#[derive(Debug, Clone, Copy, Default)]
pub struct BoxDrag {
    drag: Option<(egui::Pos2, egui::Pos2)>,
}

impl BoxDrag {
    /// The box being dragged in plot coordinates, by `t` (the last
    /// frame's transform).
    pub fn corners(&self, t: Option<PlotTransform>) -> Option<([f64; 2], [f64; 2])> {
        self.drag.zip(t).map(|((a, b), t)| {
            let at = |p: egui::Pos2| {
                let q = t.value_from_position(p);
                [q.x, q.y]
            };
            (at(a), at(b))
        })
    }

    /// Follows the drag on the plot's response `r` and says what was done
    /// when the pointer is released (or clicked).
    pub fn read(
        &mut self,
        ui: &egui::Ui,
        r: &egui::Response,
        t: &PlotTransform,
    ) -> Option<Gesture> {
        let at = |pos: egui::Pos2| {
            let q = t.value_from_position(pos);
            [q.x, q.y]
        };
        let pointer = r.interact_pointer_pos();
        if r.dragged() {
            let origin = ui.input(|i| i.pointer.press_origin());
            let from = self.drag.map(|(o, _)| o).or(origin);
            if let (Some(o), Some(pos)) = (from, pointer) {
                self.drag = Some((o, pos));
            }
        }
        let mut done = None;
        if r.drag_stopped() {
            done = match self.drag.take() {
                Some((o, last)) => {
                    let pos = pointer.unwrap_or(last);
                    let big = (pos.x - o.x).abs() >= MIN_BOX && (pos.y - o.y).abs() >= MIN_BOX;
                    Some(if big {
                        Gesture::Box(at(o), at(pos))
                    } else {
                        Gesture::Click(at(pos))
                    })
                }
                None => pointer.map(|p| Gesture::Click(at(p))),
            };
        } else if r.clicked() {
            done = pointer.map(|p| Gesture::Click(at(p)));
        }
        if !r.dragged() {
            self.drag = None;
        }
        done
    }
}

/// The box being dragged, as the plots draw it.
pub fn box_polygon((a, b): ([f64; 2], [f64; 2])) -> Polygon<'static> {
    let quad = vec![a, [b[0], a[1]], b, [a[0], b[1]]];
    Polygon::new("zoom box", PlotPoints::new(quad))
        .fill_color(egui::Color32::from_rgba_unmultiplied(40, 40, 40, 40))
        .stroke(egui::Stroke::new(1.5, egui::Color32::BLACK))
        .allow_hover(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(x: f64) -> Option<ViewBox> {
        ViewBox::from_corners([x, 0.1], [x + 1.0, 0.5])
    }

    #[test]
    fn back_forward_and_reset_walk_the_history() {
        let mut z: ZoomHistory = ZoomHistory::default();
        assert!(!z.can_back() && !z.can_forward() && z.current().is_none());
        z.push(view(1.0));
        z.push(view(2.0));
        assert_eq!(z.current(), view(2.0));
        z.back();
        assert_eq!(z.current(), view(1.0));
        assert!(z.can_forward());
        z.forward();
        assert_eq!(z.current(), view(2.0));
        z.back();
        // A new zoom drops the forward views.
        z.push(view(3.0));
        assert!(!z.can_forward());
        assert_eq!(z.position(), (2, 3));
        z.reset();
        assert_eq!(z.current(), None);
        z.back();
        assert_eq!(z.current(), view(3.0));
    }

    #[test]
    fn flat_or_non_finite_boxes_are_refused() {
        assert!(ViewBox::from_corners([1.0, 0.2], [1.0, 0.5]).is_none());
        assert!(ViewBox::from_corners([f64::NAN, 0.2], [1.0, 0.5]).is_none());
        let b = ViewBox::from_corners([2.0, 0.5], [1.0, 0.2]).unwrap();
        assert_eq!((b.v, b.mu), ((1.0, 2.0), (0.2, 0.5)));
    }
}
