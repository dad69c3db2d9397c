//! The `vortex` scene driven as the page and the CLI drive it (the Run /
//! Scene contract): every flow with the scene's defaults shows its known
//! answer within the library's tolerances (tests/vortex), a setting that
//! cannot run is set back with a notice naming it, a run that blows up or
//! loses its accuracy reports "diverged at step k: reason", the solver
//! switches without losing the run, and a tap in the sandbox drops a blob.

use particle_lab::scenes::{find, Params, Reading, Run};

fn run_with(set: &[(&str, &str)]) -> Run {
    let spec = find("vortex").expect("the vortex scene is registered");
    let mut p = Params::defaults(spec.params);
    for (k, v) in set {
        p.set_raw(k, v).unwrap_or_else(|e| panic!("{k}: {e}"));
    }
    Run::new(spec, p)
}

fn clock() -> impl Fn() -> f64 {
    let origin = std::time::Instant::now();
    move || origin.elapsed().as_secs_f64() * 1e3
}

fn reading(run: &Run, name: &str) -> Reading {
    run.observables()
        .into_iter()
        .find(|o| o.name == name)
        .unwrap_or_else(|| panic!("no observable {name}"))
        .reading
}

fn value(run: &Run, name: &str) -> f64 {
    match reading(run, name) {
        Reading::Number { value, .. } => value,
        other => panic!("{name}: {other:?}"),
    }
}

/// `flow` with the scene's defaults, `steps` steps: the readout `name`'s
/// relative error against its known answer.
fn answer(flow: &str, steps: u64, name: &str) -> (f64, Run) {
    let mut run = run_with(&[("flow", flow)]);
    run.advance(steps);
    assert_eq!(run.divergence_message(), None, "{flow}");
    let err = value(&run, &format!("{name}_error"));
    println!(
        "{flow}: {name} {} against {} ({} particles, t = {}): {err:.2e}",
        value(&run, name),
        value(&run, &format!("{name}_known")),
        value(&run, "particles"),
        value(&run, "t")
    );
    (err, run)
}

#[test]
fn the_pairs_and_the_ellipse_show_their_classical_answers() {
    // Tolerances of tests/vortex: 1% for the pairs, 2% for Kirchhoff.
    assert!(answer("co_rotating", 100, "period").0 < 0.01);
    assert!(answer("dipole", 100, "speed").0 < 0.01);
    let (err, run) = answer("kirchhoff", 70, "rotation_rate");
    assert!(err < 0.02);
    assert!(value(&run, "aspect_error") < 0.01);
}

#[test]
fn lamb_oseen_decays_as_the_exact_solution() {
    let (err, run) = answer("lamb_oseen", 20, "peak_vorticity");
    assert!(err < 0.02, "peak {err}");
    let l2 = value(&run, "vorticity_error");
    println!("Lamb-Oseen vorticity error (L2) {l2:.2e}");
    assert!(l2 < 0.01, "{l2}");
    assert!(value(&run, "effective_viscosity_error") < 0.01);
}

#[test]
fn the_viscous_merger_lands_near_the_published_ratio() {
    let mut run = run_with(&[("flow", "merger")]);
    for _ in 0..800 {
        run.advance(1);
        if reading(&run, "merger_ratio").value().is_some() {
            break;
        }
    }
    let ratio = value(&run, "merger_ratio");
    println!(
        "merger: a/b at the onset {ratio:.4}, t = {}",
        value(&run, "t")
    );
    assert!((0.2..0.27).contains(&ratio), "{ratio}");
    assert!(value(&run, "remeshes") > 0.0);
    assert!(value(&run, "remesh_circulation") < 1e-13);
}

#[test]
fn the_ellipse_beyond_a_over_b_three_breaks_up_and_the_sheet_stays_resolved() {
    let mut run = run_with(&[("flow", "kirchhoff_unstable")]);
    run.advance(350);
    let (aspect, start) = (value(&run, "aspect"), value(&run, "aspect_known"));
    println!("a/b = 4: aspect {aspect:.3} from {start}");
    assert!(aspect < 0.75 * start, "{aspect}");
    let mut sheet = run_with(&[("flow", "sheet")]);
    sheet.advance(300);
    assert_eq!(sheet.divergence_message(), None);
    assert!(value(&sheet, "spectral_tail") < 1e-3);
}

#[test]
fn a_point_vortex_sheet_and_a_huge_step_report_divergence() {
    let mut sheet = run_with(&[("flow", "sheet"), ("delta", "0")]);
    sheet.advance(100);
    let m = sheet
        .divergence_message()
        .expect("delta = 0 loses accuracy");
    println!("{m}");
    assert!(
        m.starts_with("diverged at step") && m.contains("accuracy"),
        "{m}"
    );
    let mut blow = run_with(&[("flow", "dipole"), ("scheme", "euler"), ("dt", "2")]);
    blow.advance(200);
    let m = blow.divergence_message().expect("euler at dt 2 blows up");
    println!("{m}");
    assert!(m.contains("blew up") || m.contains("non-finite"), "{m}");
}

#[test]
fn a_setting_that_cannot_run_is_set_back_with_a_notice_naming_it() {
    let cases = [
        (vec![("flow", "sheet"), ("solver", "vic")], "solver"),
        (vec![("flow", "sheet"), ("diffusion", "pse")], "diffusion"),
        (
            vec![
                ("flow", "co_rotating"),
                ("diffusion", "core_spreading"),
                ("solver", "vic"),
            ],
            "solver",
        ),
        (
            vec![
                ("flow", "lamb_oseen"),
                ("diffusion", "pse"),
                ("nu", "0.05"),
                ("dt", "2"),
            ],
            "dt",
        ),
        (vec![("flow", "co_rotating"), ("h", "0.0001")], "h"),
    ];
    for (set, param) in cases {
        let mut run = run_with(&set);
        let notes = run.notes().join("; ");
        println!("{set:?}: {notes}");
        assert!(
            notes.starts_with(&format!("{param} = ")),
            "{set:?}: {notes}"
        );
        run.advance(3);
        assert_eq!(run.divergence_message(), None, "{set:?}");
    }
    let spec = find("vortex").expect("registered");
    let mut p = Params::defaults(spec.params);
    let e = p.set_raw("theta", "wide").expect_err("not a number");
    assert!(e.message.contains("theta"), "{}", e.message);
}

#[test]
fn switching_the_solver_keeps_the_run_and_measures_it_against_the_direct_sum() {
    let mut run = run_with(&[("flow", "co_rotating")]);
    run.advance(10);
    let mut p = run.params.clone();
    p.set_raw("solver", "treecode").expect("option");
    assert!(run.reconfigure(p), "the switch restarted the run");
    assert_eq!(run.steps(), 10);
    run.advance(5);
    run.finish_work(&clock());
    let e = value(&run, "solver_error");
    println!(
        "treecode against direct: {e:.2e}, {} ms against {} ms",
        value(&run, "solver_ms"),
        value(&run, "direct_ms")
    );
    assert!(e < 1e-3, "{e}");
}

#[test]
fn rk4_keeps_the_energy_better_than_its_euler_twin_on_the_same_flow() {
    let mut run = run_with(&[
        ("flow", "co_rotating"),
        ("scheme", "rk4"),
        ("twin", "euler"),
    ]);
    for _ in 0..4 {
        run.advance(25);
        run.finish_work(&clock());
    }
    let (rk4, euler) = (
        value(&run, "energy_drift"),
        value(&run, "twin_energy_drift"),
    );
    let (p4, p1) = (
        value(&run, "period_error"),
        value(&run, "twin_period_error"),
    );
    println!("energy drift: rk4 {rk4:.2e}, euler {euler:.2e}; period error: rk4 {p4:.2e}, euler {p1:.2e}");
    assert!(euler > 100.0 * rk4, "euler {euler}, rk4 {rk4}");
    // The pair's period hardly tells them apart (both within 0.15% at t
    // = 5); the energy, which Euler's spiralling cores do not keep, does.
    assert!(p1 < 0.01 && p4 < 0.01);
    assert_eq!(value(&run, "t"), 5.0);
}

#[test]
fn a_tap_in_the_sandbox_drops_a_blob_and_a_drag_moves_it() {
    let mut run = run_with(&[("flow", "sandbox"), ("blob_sign", "negative")]);
    let (n0, c0) = (value(&run, "particles"), value(&run, "circulation"));
    let apply = |run: &mut Run, changes: Vec<(&'static str, String)>| {
        assert!(!changes.is_empty());
        let mut p = run.params.clone();
        for (k, v) in changes {
            p.set_raw(k, &v).expect("valid");
        }
        assert!(run.reconfigure(p), "the tap restarted the run");
    };
    let tap = run.press("field", 0.9, 0.9);
    apply(&mut run, tap);
    let (n1, c1) = (value(&run, "particles"), value(&run, "circulation"));
    println!("a tap: {n0} -> {n1} particles, circulation {c0} -> {c1}");
    assert!(n1 > n0 && (c1 - (c0 - 0.5)).abs() < 1e-3, "{c1}");
    let drag = run.drag("field", 1.2, 0.9);
    apply(&mut run, drag);
    run.advance(5);
    assert_eq!(run.divergence_message(), None);
    assert!(run.press("answer", 0.0, 0.0).is_empty());
}

#[test]
fn the_solvers_view_times_the_three_solvers_and_marks_the_crossover() {
    let mut run = run_with(&[("flow", "kirchhoff"), ("view", "solvers")]);
    run.finish_work(&clock());
    let s = run
        .series()
        .into_iter()
        .find(|s| s.name == "solvers")
        .expect("the comparison's table");
    let rows = |code: f64| s.rows.iter().filter(|r| r[0] == code).count();
    assert!(rows(0.0) >= 5 && rows(1.0) == rows(0.0) && rows(2.0) == rows(0.0));
    // The treecode at theta 0.5, p 4 within 1e-3 of the direct sum.
    assert!(s.rows.iter().filter(|r| r[0] == 1.0).all(|r| r[2] < 1e-3));
}
