//! Scenes: a TOML description of what the visualiser shows.
//!
//! A scene names the parameters (the paper's values unless overridden,
//! optionally through the Section 6 ratios beta and gamma), the initial
//! state, the playback speed, the effects the simulator integrates, the
//! simulator's configuration, the panels on screen and the extent of the
//! (v, mu) map. Every field has a default, unknown fields are refused, and
//! every value is validated, so a malformed file gives one clear message.
//!
//! ```toml
//! title = "Point III: stick-slip with y >= 0"
//! speed = 1.0
//! [params]
//! v = 0.6
//! mu = 0.6
//! [panels]
//! map = false
//! ```
//!
//! Effects: `[effects]` with `striker` (default true), `energy_audit`
//! (default false) and `impact = { gap = 0.001, restitution = 0.5 }` (off
//! unless given; gap in m, restitution in [0, 1]).
//!
//! The shipped scenes (`assets/scenes/*.toml`) are embedded in the binary;
//! [`Scene::load`] takes one of their names or a path to a file.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::model::{ModelError, Params, State};
use crate::sim::effects::Effects;
use crate::sim::{default_initial_state, SimConfig, SimError};

/// The shipped scenes: (name, TOML text).
pub const SHIPPED: &[(&str, &str)] = &[
    ("default", include_str!("../assets/scenes/default.toml")),
    ("point-i", include_str!("../assets/scenes/point-i.toml")),
    ("point-ii", include_str!("../assets/scenes/point-ii.toml")),
    ("point-iii", include_str!("../assets/scenes/point-iii.toml")),
    ("point-iv", include_str!("../assets/scenes/point-iv.toml")),
    (
        "beta0.3-gamma1.0",
        include_str!("../assets/scenes/beta0.3-gamma1.0.toml"),
    ),
    (
        "beta0.3-gamma1.2",
        include_str!("../assets/scenes/beta0.3-gamma1.2.toml"),
    ),
    (
        "beta0.4-gamma1.2",
        include_str!("../assets/scenes/beta0.4-gamma1.2.toml"),
    ),
    ("gamma3", include_str!("../assets/scenes/gamma3.toml")),
    ("gamma6", include_str!("../assets/scenes/gamma6.toml")),
    (
        "impact-stick-slip",
        include_str!("../assets/scenes/impact-stick-slip.toml"),
    ),
    (
        "impact-chatter",
        include_str!("../assets/scenes/impact-chatter.toml"),
    ),
    (
        "impact-regime",
        include_str!("../assets/scenes/impact-regime.toml"),
    ),
    (
        "impact-contact-cycle",
        include_str!("../assets/scenes/impact-contact-cycle.toml"),
    ),
];

/// Why a scene could not be loaded.
#[derive(Debug, Error)]
pub enum SceneError {
    #[error("no scene `{name}`: not a shipped scene ({known}) and no such file")]
    Unknown { name: String, known: String },
    #[error("cannot read scene file {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("scene {origin} is not valid TOML for a scene: {message}")]
    Syntax { origin: String, message: String },
    /// A value the model or the simulator refused, in the scene's keys.
    #[error("scene {origin}: {message}")]
    Invalid { origin: String, message: String },
    #[error("scene {origin}: `{name}` {why}")]
    Value {
        origin: String,
        name: &'static str,
        why: String,
    },
}

/// The Section 6 ratios; when given they set m2 and k2 (keeping m1, k1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ratios {
    pub beta: f64,
    pub gamma: f64,
}

/// Which panels are on screen. A hidden panel computes nothing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ShownPanels {
    pub controls: bool,
    pub phase: bool,
    pub traces: bool,
    pub map: bool,
    pub readout: bool,
}

impl Default for ShownPanels {
    fn default() -> Self {
        Self {
            controls: true,
            phase: true,
            traces: true,
            map: true,
            readout: true,
        }
    }
}

/// The (v, mu) window of the regime map (the model's one type, so that
/// scene files, the CLI, the app and the analysis share one).
pub use crate::model::MapExtent;

/// A scene as written in its file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    /// One line shown in the top bar.
    pub title: String,
    /// What the scene shows (tooltip of the scene picker).
    pub description: String,
    pub params: Params,
    pub ratios: Option<Ratios>,
    /// Initial state [x1, x1', x2, x2']; default: stuck to the belt at rest.
    pub initial: Option<State>,
    /// Simulated seconds per wall-clock second.
    pub speed: f64,
    /// Drawing magnification of the displacements in the mechanism view.
    pub magnification: f64,
    pub effects: Effects,
    pub sim: SimConfig,
    pub panels: ShownPanels,
    pub map: MapExtent,
    /// Seconds of history shown by the time traces.
    pub trace_window: f64,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            title: "Paper parameters, v = 1 m/s, mu = 0.3".into(),
            description: String::new(),
            params: Params::default(),
            ratios: None,
            initial: None,
            speed: 1.0,
            magnification: 20.0,
            effects: Effects::default(),
            sim: SimConfig::default(),
            panels: ShownPanels::default(),
            map: MapExtent::default(),
            trace_window: 5.0,
        }
    }
}

/// Playback speeds the simulation thread accepts (x real time).
pub const SPEED_RANGE: (f64, f64) = (0.01, 100.0);

impl Scene {
    /// Loads a shipped scene by name, or a file by path.
    pub fn load(name_or_path: &str) -> Result<Self, SceneError> {
        if let Some((_, text)) = SHIPPED.iter().find(|(n, _)| *n == name_or_path) {
            return Self::parse(text, name_or_path);
        }
        let path = Path::new(name_or_path);
        if path.is_file() {
            return Self::from_file(path);
        }
        Err(SceneError::Unknown {
            name: name_or_path.to_string(),
            known: SHIPPED
                .iter()
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", "),
        })
    }

    /// Reads and parses a scene file.
    pub fn from_file(path: &Path) -> Result<Self, SceneError> {
        let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses and validates scene text; `origin` names it in messages.
    pub fn parse(text: &str, origin: &str) -> Result<Self, SceneError> {
        let mut scene: Scene = toml::from_str(text).map_err(|e| SceneError::Syntax {
            origin: origin.to_string(),
            message: e
                .to_string()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" "),
        })?;
        if let Some(r) = scene.ratios {
            for (name, value) in [("ratios.beta", r.beta), ("ratios.gamma", r.gamma)] {
                if !(value.is_finite() && value > 0.0) {
                    return Err(value_error(origin, name, "must be a positive number"));
                }
            }
            scene.params.set_ratios(r.beta, r.gamma);
        }
        scene.validate(origin)?;
        Ok(scene)
    }

    fn validate(&self, origin: &str) -> Result<(), SceneError> {
        let invalid = |message: String| SceneError::Invalid {
            origin: origin.to_string(),
            message,
        };
        let model =
            |e: ModelError| invalid(e.message(&self.params, self.ratios.is_some(), &key_of));
        self.params.validate().map_err(model)?;
        self.sim
            .validate()
            .map_err(|e| invalid(sim_message(&e, &model)))?;
        self.effects
            .validate()
            .map_err(|e| invalid(sim_message(&e, &model)))?;
        if let Some(x) = self.initial {
            self.params.validate_state(&x).map_err(model)?;
        }
        if !(self.speed.is_finite() && (SPEED_RANGE.0..=SPEED_RANGE.1).contains(&self.speed)) {
            return Err(value_error(origin, "speed", "must lie in [0.01, 100]"));
        }
        if !(self.magnification.is_finite() && (1.0..=1000.0).contains(&self.magnification)) {
            return Err(value_error(
                origin,
                "magnification",
                "must lie in [1, 1000]",
            ));
        }
        if !(self.trace_window.is_finite() && (0.1..=60.0).contains(&self.trace_window)) {
            return Err(value_error(
                origin,
                "trace_window",
                "must lie in [0.1, 60] s",
            ));
        }
        for (name, (a, b, n)) in [("map.v", self.map.v), ("map.mu", self.map.mu)] {
            if !(a.is_finite() && b.is_finite() && a >= 0.0 && b > a && (2..=200).contains(&n)) {
                return Err(value_error(
                    origin,
                    name,
                    "needs 0 <= start < end and 2..=200 points",
                ));
            }
        }
        Ok(())
    }

    /// The scene as TOML text that [`Scene::parse`] reads back equal.
    pub fn to_toml(&self) -> Result<String, toml::ser::Error> {
        toml::to_string(self)
    }

    /// The initial state the scene asks for.
    pub fn initial_state(&self) -> State {
        self.initial
            .unwrap_or_else(|| default_initial_state(self.params.v))
    }
}

/// The scene key a model field or state component is written under.
fn key_of(name: &str) -> String {
    match name {
        "x1" | "dx1" | "x2" | "dx2" => format!("`initial` component {name}"),
        "beta" | "gamma" => format!("`ratios.{name}`"),
        "stribeck_ratio" | "stribeck_velocity" => format!("`params.friction.{name}`"),
        "gap" | "restitution" => format!("`effects.impact.{name}`"),
        other => format!("`params.{other}`"),
    }
}

/// A simulator or effects refusal named by the scene's keys (`model`
/// words a model error).
fn sim_message(e: &SimError, model: &dyn Fn(ModelError) -> SceneError) -> String {
    match e {
        SimError::Model(m) => match model(m.clone()) {
            SceneError::Invalid { message, .. } => message,
            other => other.to_string(),
        },
        SimError::Setting { name, why } => {
            let key = match *name {
                "rtol" => "sim.tol.rtol",
                "atol" => "sim.tol.atol",
                "dt" => "sim.output_dt",
                "section" => "sim.section",
                "zeno" => "sim.zeno_count / sim.zeno_span",
                "impact" => "effects.impact",
                other => other,
            };
            format!("`{key}` {why}")
        }
        other => other.to_string(),
    }
}

fn value_error(origin: &str, name: &'static str, why: &str) -> SceneError {
    SceneError::Value {
        origin: origin.to_string(),
        name,
        why: why.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every shipped scene parses and validates.
    #[test]
    fn shipped_scenes_load() {
        for (name, _) in SHIPPED {
            Scene::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }

    /// `[effects] impact = { gap, restitution }` switches the impacts on.
    #[test]
    fn impact_effect_parses() {
        let s = Scene::parse(
            "[effects]\nimpact = { gap = 0.002, restitution = 0.3 }\n",
            "test",
        )
        .unwrap();
        let law = s.effects.impact.unwrap();
        assert_eq!((law.gap, law.restitution), (0.002, 0.3));
        assert!(Scene::parse("", "test").unwrap().effects.impact.is_none());
    }

    /// An initial state out of range, a stiff or a far too slow striker
    /// are refused when the scene loads, naming the key to change.
    #[test]
    fn out_of_range_states_and_ratios_name_their_key() {
        let err = |t: &str| Scene::parse(t, "test").unwrap_err().to_string();
        let far = err("initial = [1e10, 0.0, 0.0, 0.0]");
        assert!(far.contains("`initial` component x1"), "{far}");
        let fast = err("initial = [0.0, 0.0, 0.0, 1e300]");
        assert!(fast.contains("`initial` component dx2"), "{fast}");
        let heavy = err("[ratios]\nbeta = 1e9\ngamma = 0.75");
        assert!(
            heavy.contains("too stiff") && heavy.contains("`ratios.beta`"),
            "{heavy}"
        );
        let slow = err("[ratios]\nbeta = 0.4\ngamma = 1e-9");
        assert!(slow.contains("`ratios.gamma`"), "{slow}");
        assert!(Scene::parse("initial = [0.01, 0.0, 0.0, 0.0]", "test").is_ok());
    }

    /// Ratios set m2 and k2 so that beta and gamma read back.
    #[test]
    fn ratios_apply() {
        let s = Scene::parse("[ratios]\nbeta = 0.3\ngamma = 1.2\n", "test").unwrap();
        assert!((s.params.beta() - 0.3).abs() < 1e-12);
        assert!((s.params.gamma() - 1.2).abs() < 1e-12);
    }

    /// Every shipped scene, written out and read back, is the same scene.
    #[test]
    fn scenes_round_trip_through_toml() {
        for (name, _) in SHIPPED {
            let mut s = Scene::load(name).unwrap();
            // Ratios are applied on load; the written file carries m2, k2.
            s.ratios = None;
            let text = s.to_toml().unwrap();
            let back = Scene::parse(&text, name).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
            assert_eq!(back, s, "{name}:\n{text}");
        }
    }

    /// Malformed scenes are refused with a message naming the problem.
    #[test]
    fn malformed_scenes_are_refused() {
        let err = |t: &str| Scene::parse(t, "test").unwrap_err().to_string();
        assert!(err("speed = \"fast\"").contains("speed"));
        assert!(err("colour = 3").contains("colour"));
        assert!(err("[params]\nmu = -1.0").contains("mu"));
        assert!(err("speed = 1000.0").contains("speed"));
        assert!(err("[map]\nv = [1.0, 0.5, 10]").contains("map.v"));
        assert!(
            err("initial = [0.0, 1.0]").contains("initial")
                || err("initial = [0.0, 1.0]").contains("4")
        );
        assert!(err("[effects]\nimpact = { gap = -1.0, restitution = 0.5 }").contains("gap"));
        assert!(
            err("[effects]\nimpact = { gap = 0.01, restitution = 2.0 }").contains("restitution")
        );
        assert!(err("[effects]\nimpact = { gap = 0.01 }").contains("restitution"));
        assert!(
            err("[effects]\nstriker = false\nimpact = { gap = 0.01, restitution = 0.5 }")
                .contains("striker")
        );
        assert!(err("[sim]\noutput_dt = -1.0").contains("`sim.output_dt`"));
        assert!(!err("[sim]\noutput_dt = -1.0").contains("`dt`"));
        assert!(err("[params]\nmu = -1.0").contains("`params.mu`"));
        let stribeck = "[params.friction]\nlaw = \"stribeck\"\nstribeck_ratio = 2.0\n\
                        stribeck_velocity = 0.5";
        assert!(err(stribeck).contains("`params.friction.stribeck_ratio`"));
        assert!(!err(stribeck).contains("kinetic_ratio"));
        assert!(Scene::load("no-such-scene")
            .unwrap_err()
            .to_string()
            .contains("point-iii"));
    }
}
