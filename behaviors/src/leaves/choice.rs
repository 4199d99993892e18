//! The strategy-choice leaves: `strategy_for_verdict` (probe verdict -> `{strategy}`),
//! `select_grasp_point` (strategy -> grasp pair name, Sec. III-D 2) and `mission_failure`
//! (ends a branch with a reason).

use std::rc::Rc;

use haul_engine::{In, LeafKind, LeafSpec, Out, PortIndex, PortSpec, PortType, Status, TickCtx};

use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::strategy::select_grasp;

/// A synchronous leaf body.
pub type SyncLeaf = Box<dyn FnMut(&mut TickCtx<'_, MissionContext>) -> Status>;

/// Declaration of `strategy_for_verdict`.
pub fn strategy_for_verdict_spec() -> LeafSpec {
    LeafSpec {
        name: "strategy_for_verdict",
        doc: "Writes the strategy whose YAML key motion gives this probe verdict; fails if none does (e.g. `still`).",
        kind: LeafKind::Condition,
        ports: vec![
            PortSpec::input(
                "probe",
                PortType::String,
                "probe name: leaving_floor or tilt_slide",
            ),
            PortSpec::input(
                "verdict",
                PortType::String,
                "the probe's verdict, e.g. {lf_verdict}",
            ),
            PortSpec::output("strategy", PortType::String, "the strategy proved")
                .with_default_key("strategy"),
        ],
    }
}

/// Builds `strategy_for_verdict`.
pub fn strategy_for_verdict(p: &PortIndex<'_>) -> Result<SyncLeaf, String> {
    let probe: In<Rc<str>> = p.input("probe")?;
    let verdict: In<Rc<str>> = p.input("verdict")?;
    let out: Out<Rc<str>> = p.output("strategy")?;
    Ok(Box::new(move |ctx| {
        let (pr, v) = match (ctx.read(&probe), ctx.read(&verdict)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), _) | (_, Err(e)) => return fail(ctx, "strategy_for_verdict", e.to_string()),
        };
        let Some(name) = ctx
            .user()
            .strategies
            .for_verdict(&pr, &v)
            .map(|s| s.name.clone())
        else {
            let now = ctx.now_s();
            ctx.user().record.note(
                now,
                format!("strategy_for_verdict: {pr} said `{v}`: no strategy proved"),
            );
            return Status::Failure;
        };
        match ctx.write(&out, Rc::from(name.as_str())) {
            Ok(()) => Status::Success,
            Err(e) => fail(ctx, "strategy_for_verdict", e.to_string()),
        }
    }))
}

/// Declaration of `select_grasp_point`.
pub fn select_grasp_point_spec() -> LeafSpec {
    LeafSpec {
        name: "select_grasp_point",
        doc: "Sec. III-D 2: the grasp pair the strategy's rule picks (low for push, high for pivot, centre for lift).",
        kind: LeafKind::Condition,
        ports: vec![
            PortSpec::input("strategy", PortType::String, "strategy name")
                .with_default_key("strategy"),
            PortSpec::output("grasp", PortType::String, "grasp pair name")
                .with_default_key("grasp"),
        ],
    }
}

/// Builds `select_grasp_point`.
pub fn select_grasp_point(p: &PortIndex<'_>) -> Result<SyncLeaf, String> {
    let strategy: In<Rc<str>> = p.input("strategy")?;
    let out: Out<Rc<str>> = p.output("grasp")?;
    Ok(Box::new(move |ctx| {
        let name = match ctx.read(&strategy) {
            Ok(n) => n,
            Err(e) => return fail(ctx, "select_grasp_point", e.to_string()),
        };
        let m = ctx.user();
        let picked = match m.strategies.get(&name) {
            _ if m.object.boxes().is_empty() => Err(
                "there is no object in this world (bt-run runs a robot tree without --object in an empty world; pass --object NAME)".to_string(),
            ),
            None => Err(format!("unknown strategy `{name}`")),
            Some(s) => select_grasp(&m.object, &s.grasp)
                .map(|g| g.name.clone())
                .map_err(|e| e.to_string()),
        };
        match picked {
            Ok(g) => match ctx.write(&out, Rc::from(g.as_str())) {
                Ok(()) => Status::Success,
                Err(e) => fail(ctx, "select_grasp_point", e.to_string()),
            },
            Err(e) => fail(ctx, "select_grasp_point", e),
        }
    }))
}

/// Declaration of `mission_failure`.
pub fn mission_failure_spec() -> LeafSpec {
    LeafSpec {
        name: "mission_failure",
        doc: "Fails, recording `reason` in the mission notes (e.g. no probe proved any strategy).",
        kind: LeafKind::Condition,
        ports: vec![PortSpec::input(
            "reason",
            PortType::String,
            "why the mission fails",
        )],
    }
}

/// Builds `mission_failure`.
pub fn mission_failure(p: &PortIndex<'_>) -> Result<SyncLeaf, String> {
    let reason: In<Rc<str>> = p.input("reason")?;
    Ok(Box::new(move |ctx| {
        let r = ctx
            .read(&reason)
            .map(|r| r.to_string())
            .unwrap_or_else(|e| e.to_string());
        fail(ctx, "mission_failure", r)
    }))
}

/// Declaration of `strings_equal`.
pub fn strings_equal_spec() -> LeafSpec {
    LeafSpec {
        name: "strings_equal",
        doc: "Succeeds if two string ports hold the same text (e.g. the probe grasp and the strategy's grasp).",
        kind: LeafKind::Condition,
        ports: vec![
            PortSpec::input("a", PortType::String, "first string"),
            PortSpec::input("b", PortType::String, "second string"),
        ],
    }
}

/// Builds `strings_equal`.
pub fn strings_equal(p: &PortIndex<'_>) -> Result<SyncLeaf, String> {
    let a: In<Rc<str>> = p.input("a")?;
    let b: In<Rc<str>> = p.input("b")?;
    Ok(Box::new(move |ctx| match (ctx.read(&a), ctx.read(&b)) {
        (Ok(x), Ok(y)) if x == y => Status::Success,
        (Ok(_), Ok(_)) => Status::Failure,
        (Err(e), _) | (_, Err(e)) => fail(ctx, "strings_equal", e.to_string()),
    }))
}
