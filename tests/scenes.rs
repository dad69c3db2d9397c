//! Every scene of the registry, as a student meets it (issue 11): at load,
//! after steps and its background work, with each option of each choice,
//! and after a forced divergence, nothing a reader sees says "undefined",
//! "NaN", "Infinity" or "unbounded", and every number readout is finite.
//! Also what each scene declares for the page: what to try, the
//! parameters that do not apply (which must be parameters it has).

use particle_lab::render::{Figure, Item};
use particle_lab::scenes::{registry, Kind, Params, Reading, Run, SceneSpec};

const BANNED: [&str; 4] = ["undefined", "NaN", "Infinity", "unbounded"];

/// Every text the page or the CLI shows of a run.
fn texts(run: &Run) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for o in run.observables() {
        if let Reading::Number { value, .. } = o.reading {
            assert!(
                value.is_finite(),
                "{}: {} reads {value}",
                run.spec.name,
                o.name
            );
        }
        out.extend([o.label, o.reading.text()]);
    }
    for s in run.series() {
        out.push(s.name);
        out.extend(s.columns);
    }
    out.extend(figure_texts(&run.figure()));
    out.extend(run.divergence_message());
    out.extend(run.notes().iter().cloned());
    out.extend(run.inactive().iter().map(|(_, why)| why.to_string()));
    out.extend(run.still().map(String::from));
    out
}

fn figure_texts(f: &Figure) -> Vec<String> {
    let mut out = Vec::new();
    for p in &f.panels {
        out.extend([p.title.clone(), p.x.label.clone(), p.y.label.clone()]);
        out.extend(p.colorbar.iter().map(|c| c.label.clone()));
        for item in &p.items {
            match item {
                Item::Line { label, .. }
                | Item::Markers { label, .. }
                | Item::Rects { label, .. } => out.extend(label.clone()),
                Item::Text { text, .. } => out.push(text.clone()),
                Item::Field { scale, .. } => out.push(scale.label.clone()),
            }
        }
    }
    out
}

fn assert_honest(run: &Run, when: &str) {
    for t in texts(run) {
        for word in BANNED {
            assert!(
                !t.contains(word),
                "{} ({when}, {:?}): '{t}' says {word}",
                run.spec.name,
                run.params.changed_pairs()
            );
        }
    }
}

/// A scene, its parameter pairs, the steps to run, and a word the
/// divergence message must hold.
type Divergence = (
    &'static str,
    &'static [(&'static str, &'static str)],
    u64,
    &'static str,
);

fn run_with(spec: &'static SceneSpec, set: &[(&str, &str)]) -> Run {
    let mut p = Params::defaults(spec.params);
    for (k, v) in set {
        p.set_raw(k, v)
            .unwrap_or_else(|e| panic!("{}: {e}", spec.name));
    }
    Run::new(spec, p)
}

fn clock() -> impl Fn() -> f64 {
    let origin = std::time::Instant::now();
    move || origin.elapsed().as_secs_f64() * 1e3
}

#[test]
fn every_scene_reads_honestly_at_load_and_after_stepping_and_its_sweeps() {
    for spec in registry() {
        assert!(!spec.try_this.is_empty(), "{}: no what-to-try", spec.name);
        let mut run = run_with(spec, &[]);
        assert_honest(&run, "at load");
        for (name, _) in run.inactive() {
            assert!(
                spec.params.iter().any(|p| p.name == name),
                "{}: inactive '{name}' is not a parameter",
                spec.name
            );
        }
        run.advance(30);
        run.finish_work(&clock());
        assert_honest(&run, "after 30 steps and the background work");
    }
}

#[test]
fn every_option_of_every_choice_builds_a_scene_that_reads_honestly() {
    for spec in registry() {
        for p in spec.params {
            let options = match &p.kind {
                Kind::Choice { options } | Kind::Set { options } => options,
                Kind::Range { .. } => continue,
            };
            for (option, _) in options.iter() {
                let run = run_with(spec, &[(p.name, option)]);
                assert_honest(&run, &format!("{} = {option}", p.name));
            }
        }
    }
}

#[test]
fn a_forced_divergence_names_its_reason_and_reads_honestly() {
    let cases: [Divergence; 5] = [
        (
            "stability",
            &[("scheme", "euler"), ("dt", "3")],
            5000,
            "outside its region",
        ),
        (
            "integrators",
            &[
                ("problem", "stiff"),
                ("stiffness", "10000"),
                ("scheme", "euler"),
                ("dt", "0.1"),
            ],
            400,
            "keeps it inside",
        ),
        (
            "lyapunov",
            &[
                ("dt", "0.02"),
                ("temperature", "3"),
                ("density", "1.1"),
                ("equilibrate", "0"),
            ],
            500,
            "apart (below 0.6)",
        ),
        (
            "md",
            &[
                ("cells", "4"),
                ("density", "1.2"),
                ("temperature", "5"),
                ("dt", "0.02"),
            ],
            3000,
            "apart",
        ),
        (
            "neighbours",
            &[("density", "0.9"), ("temperature", "5"), ("dt", "0.02")],
            3000,
            "apart",
        ),
    ];
    for (scene, set, steps, why) in cases {
        let spec = registry().iter().find(|s| s.name == scene).unwrap();
        let mut run = run_with(spec, set);
        run.advance(steps);
        let message = run
            .divergence_message()
            .unwrap_or_else(|| panic!("{scene} {set:?} did not diverge in {steps} steps"));
        assert!(message.contains(why), "{scene}: {message}");
        assert_honest(&run, "after a divergence");
    }
}

/// The cases issue 11 saw: the integrators' convergence view on the
/// pendulum at dt = 0.1 ("explicit Euler: slope NaN (order 1)") and its
/// work-precision view, the round-off U-curve ("truncation slope =
/// undefined"), finished.
#[test]
fn the_cases_seen_in_issue_11_read_honestly_once_their_sweeps_finish() {
    let cases: [(&str, &[(&str, &str)]); 3] = [
        (
            "integrators",
            &[
                ("view", "convergence"),
                ("problem", "pendulum"),
                ("dt", "0.1"),
                ("scheme", "euler,rk4"),
            ],
        ),
        (
            "integrators",
            &[("view", "work-precision"), ("scheme", "euler,rk4")],
        ),
        ("roundoff", &[("format", "f64"), ("t_final", "0.3")]),
    ];
    for (scene, set) in cases {
        let spec = registry().iter().find(|s| s.name == scene).unwrap();
        let mut run = run_with(spec, set);
        assert_honest(&run, "at load");
        run.finish_work(&clock());
        assert_honest(&run, "after its sweeps");
    }
}
