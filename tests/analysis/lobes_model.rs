//! The lobes of the striker's portrait at the points of Figs. 15 and 16,
//! counted on the model (the paper: floor(gamma) lobes, 10 and 3).

use stickslip::analysis::studies::lobes::lobes;
use stickslip::model::Params;

/// Fig. 15 (beta 0.3, gamma 10, v 0.5 m/s, mu 0.5): the portrait is one
/// turn with shallow bumps, about ten of them visible; the count is the
/// envelope's maxima, 10 (the striker's coupled mode is 1.14 times
/// omega2 = 10 omega1, and the stick phase lengthens the period, so a few
/// more than floor(gamma) is physical; the shallow ones at the sides
/// ride along the curve and are left out).
#[test]
fn fig15_shows_about_ten_lobes() {
    let p = Params::paper(0.5, 0.5).with_ratios(0.3, 10.0);
    let r = lobes(&p, &Default::default()).unwrap();
    let n = r.lobes.unwrap();
    assert!((9..=13).contains(&n), "{n} lobes: {r:?}");
    assert_eq!(r.period, "period-1");
}

/// Fig. 16 (gamma 3): three lobes, as the paper says.
#[test]
fn fig16_shows_three_lobes() {
    let p = Params::paper(0.5, 0.5).with_ratios(0.3, 3.0);
    let r = lobes(&p, &Default::default()).unwrap();
    assert_eq!(r.lobes, Some(3), "{r:?}");
}
