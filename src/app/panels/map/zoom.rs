//! The map's zoom history: back, forward and reset, as a browser's.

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

/// Views visited: `None` is the scene's own extent.
#[derive(Debug, Clone)]
pub struct ZoomHistory {
    views: Vec<Option<ViewBox>>,
    at: usize,
}

impl Default for ZoomHistory {
    fn default() -> Self {
        Self {
            views: vec![None],
            at: 0,
        }
    }
}

impl ZoomHistory {
    /// The view shown (None: the scene's extent).
    pub fn current(&self) -> Option<ViewBox> {
        self.views.get(self.at).copied().flatten()
    }
    /// Goes to `view`, dropping the views one could go forward to.
    pub fn push(&mut self, view: Option<ViewBox>) {
        if view == self.current() {
            return;
        }
        self.views.truncate(self.at + 1);
        self.views.push(view);
        self.at = self.views.len() - 1;
    }
    /// Back to the scene's extent (itself a step back can undo).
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
    /// How many views there are and which one is shown.
    pub fn position(&self) -> (usize, usize) {
        (self.at, self.views.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(x: f64) -> Option<ViewBox> {
        ViewBox::from_corners([x, 0.1], [x + 1.0, 0.5])
    }

    #[test]
    fn back_forward_and_reset_walk_the_history() {
        let mut z = ZoomHistory::default();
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
