//! Grasp-point selection (Sec. III-D 2): low for push, high for pivot, nearest the shape
//! centre for lift, or a named candidate.

use super::error::StrategyError;
use super::spec::GraspRule;
use crate::object_model::{GraspPair, ObjectModel};

/// Picks the grasp candidate of `object` that `rule` asks for. Heights and distances are
/// measured in the object frame on the pair's midpoint; ties go to the candidate listed first.
/// Errors when the object has no candidate or the named one does not exist.
pub fn select_grasp<'a>(
    object: &'a ObjectModel,
    rule: &GraspRule,
) -> Result<&'a GraspPair, StrategyError> {
    let origin = format!("object `{}`", object.name());
    let first = object
        .grasp_points()
        .first()
        .ok_or_else(|| StrategyError::new(&origin, "has no grasp-point candidate"))?;
    let pick_min = |score: &dyn Fn(&GraspPair) -> f64| {
        let mut best = first;
        for g in &object.grasp_points()[1..] {
            if score(g) < score(best) {
                best = g;
            }
        }
        best
    };
    match rule {
        GraspRule::Lowest => Ok(pick_min(&|g| g.height_m())),
        GraspRule::Highest => Ok(pick_min(&|g| -g.height_m())),
        GraspRule::NearestCentre => {
            let c = object.shape_centre_m().coords;
            Ok(pick_min(&|g| (g.midpoint_m() - c).norm()))
        }
        GraspRule::Named(name) => object.grasp_pair(name).ok_or_else(|| {
            let known: Vec<&str> = object
                .grasp_points()
                .iter()
                .map(|g| g.name.as_str())
                .collect();
            StrategyError::new(
                &origin,
                format!(
                    "has no grasp candidate `{name}` (known: {})",
                    known.join(", ")
                ),
            )
        }),
    }
}
