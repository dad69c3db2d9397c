//! A scene on a page: the run, whether it plays, its speed, a shared
//! link's steps still to replay, and the one place commands are applied.

use super::command::Command;
use super::query;
use super::request::{host_number, SceneRequest, MAX_SPEED};
use crate::scenes::{Params, Run, SceneSpec};

/// Which pointer action a Press or Drag command is.
enum PointerKind {
    Press,
    Drag,
}

pub struct Session {
    pub run: Run,
    pub playing: bool,
    pub speed: u64,
    pub embed: bool,
    /// The embed's control list and trusted origins, kept for its links.
    pub controls: Option<Vec<&'static str>>,
    pub origins: Vec<String>,
    /// Steps of a shared link not replayed yet, and how many there were.
    replay: (u64, u64),
    /// Background work was under way at the last frame.
    working: bool,
}

/// What a command did, for the host to show.
#[derive(Debug, Default, PartialEq)]
pub struct Outcome {
    /// Clamped, refused or explained values, in words.
    pub notices: Vec<String>,
    /// The state changed: draw again.
    pub redraw: bool,
    /// The URL should show the new state.
    pub url: bool,
    /// An embedding page asked whether we listen.
    pub hello: bool,
}

/// What a frame did.
#[derive(Debug, Default, PartialEq)]
pub struct Frame {
    pub redraw: bool,
    pub url: bool,
    /// Work in progress: what it is and the fraction done.
    pub progress: Option<(String, f64)>,
}

impl Session {
    /// The scene the request asks for; its steps are replayed in slices
    /// by [`Session::frame`], so a long shared link shows progress instead
    /// of a frozen page.
    pub fn new(req: &SceneRequest) -> Session {
        Session {
            run: Run::new(req.spec, req.params.clone()),
            playing: false,
            speed: req.speed,
            embed: req.embed,
            controls: req.controls.clone(),
            origins: req.origins.clone(),
            replay: (req.steps, req.steps),
            working: false,
        }
    }

    pub fn spec(&self) -> &'static SceneSpec {
        self.run.spec
    }

    /// True while a shared link's steps are still being replayed.
    pub fn replaying(&self) -> bool {
        self.replay.0 > 0
    }

    /// Applies one command; every way of acting on a scene comes here.
    pub fn apply(&mut self, command: Command) -> Outcome {
        let command_kind = match command {
            Command::Press { .. } => PointerKind::Press,
            _ => PointerKind::Drag,
        };
        let mut out = Outcome {
            redraw: true,
            ..Outcome::default()
        };
        match command {
            Command::Toggle => {
                let on = !self.playing;
                self.set_playing(on, &mut out);
            }
            Command::Play => self.set_playing(true, &mut out),
            Command::Pause => self.set_playing(false, &mut out),
            Command::Step(n) => {
                if self.replaying() {
                    self.replay.0 += n;
                    self.replay.1 += n;
                } else {
                    self.run.advance(n);
                }
                out.url = true;
            }
            Command::Reset => {
                self.run = Run::new(self.run.spec, self.run.params.clone());
                self.playing = false;
                self.replay = (0, 0);
                out.url = true;
            }
            Command::Set(pairs) => self.set(&pairs, &mut out),
            Command::Speed(raw) => {
                let spec = (self.run.spec.speed, 1, MAX_SPEED);
                self.speed = host_number(Some(&raw), "speed", spec, &mut out.notices);
                out.url = true;
            }
            Command::Press { panel, x, y } | Command::Drag { panel, x, y } => {
                let changes = match command_kind {
                    PointerKind::Press => self.run.press(&panel, x, y),
                    PointerKind::Drag => self.run.drag(&panel, x, y),
                };
                if changes.is_empty() {
                    out.redraw = false;
                } else {
                    let pairs: Vec<(String, String)> = changes
                        .into_iter()
                        .map(|(k, v)| (k.to_string(), v))
                        .collect();
                    self.set(&pairs, &mut out);
                }
            }
            Command::Hello => {
                out.hello = true;
                out.redraw = false;
            }
        }
        out
    }

    fn set_playing(&mut self, on: bool, out: &mut Outcome) {
        if on {
            if let Some(msg) = self.run.divergence_message() {
                out.notices
                    .push(format!("{msg}. Press Reset to start again."));
                self.playing = false;
                return;
            }
            if let Some(why) = self.run.still() {
                out.notices
                    .push(format!("Play does nothing in this view: {why}"));
                self.playing = false;
                return;
            }
        }
        self.playing = on;
        out.url = !on;
    }

    fn set(&mut self, pairs: &[(String, String)], out: &mut Outcome) {
        let mut params: Params = self.run.params.clone();
        let parsed = params.apply(pairs.iter().map(|(k, v)| (k.as_str(), v.as_str())));
        out.notices.extend(parsed.notes);
        out.notices.extend(
            parsed
                .errors
                .into_iter()
                .map(|e| format!("ignored: {}", e.message)),
        );
        if !self.run.reconfigure(params) {
            // A new run: a shared link's remaining steps belong to the old one.
            self.replay = (0, 0);
        }
        // What the scene corrected because of other values (a cutoff
        // shortened to the box): said, and the URL shows the value used.
        out.notices.extend(self.run.notes().iter().cloned());
        out.url = true;
    }

    /// The notices a page shows on load: the URL's, then the scene's own
    /// corrections.
    pub fn opening_notices(&self, req: &SceneRequest) -> Vec<String> {
        let mut all = req.notices.clone();
        all.extend(self.run.notes().iter().cloned());
        all
    }

    /// Why Play and Step are refused now, if they are: a diverged run, or
    /// a view that stepping does not change.
    pub fn why_not_play(&self) -> Option<String> {
        if self.run.divergence_message().is_some() {
            return Some("the run diverged: press Reset".into());
        }
        self.run
            .still()
            .map(|why| format!("nothing here moves with steps: {why}"))
    }

    /// One animation frame: replay a slice of a shared link, or advance by
    /// `speed` steps if playing; then a slice of background work. `clock`
    /// gives milliseconds; a frame spends about `budget_ms` at most.
    pub fn frame(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Frame {
        let begin = clock();
        let mut f = Frame::default();
        if self.replaying() {
            while self.replay.0 > 0 && clock() - begin < budget_ms {
                self.replay.0 -= 1;
                if !self.run.step() {
                    self.replay.0 = 0;
                }
            }
            let (left, total) = self.replay;
            let done = 1.0 - left as f64 / total.max(1) as f64;
            f.progress = Some((
                format!(
                    "replaying the shared link: step {} of {total}",
                    total - left
                ),
                done,
            ));
            f.redraw = true;
            f.url = left == 0;
            return f;
        }
        if self.playing {
            self.run.advance(self.speed);
            f.redraw = true;
            if self.run.divergence_message().is_some() {
                self.playing = false;
                f.url = true;
            }
        }
        let left = budget_ms - (clock() - begin);
        let work = self.run.work(clock, left.max(1.0));
        if let Some(done) = work {
            f.progress = Some((self.run.work_label().to_string(), done));
        }
        // Draw while work runs, and once more when it has finished.
        f.redraw |= work.is_some() || self.working;
        self.working = work.is_some();
        f
    }

    /// The query that reproduces this state: every parameter, the steps
    /// (those still to replay included) and the speed.
    pub fn query(&self, embed: bool) -> String {
        let values: Vec<(&str, String)> = self
            .run
            .params
            .iter()
            .map(|(k, v)| (k, v.to_string()))
            .collect();
        let mut pairs: Vec<(&str, &str)> = vec![("scene", self.run.spec.name)];
        pairs.extend(values.iter().map(|(k, v)| (*k, v.as_str())));
        let steps = (self.run.steps() + self.replay.0).to_string();
        let speed = self.speed.to_string();
        pairs.push(("steps", &steps));
        pairs.push(("speed", &speed));
        let controls = self.controls.as_ref().map(|c| c.join(","));
        let origins = self.origins.join(",");
        if embed {
            pairs.push(("embed", "1"));
            if let Some(c) = &controls {
                pairs.push(("controls", c));
            }
            if !origins.is_empty() {
                pairs.push(("origin", &origins));
            }
        }
        query::build(pairs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::page::request::{parse, Request};

    fn session(q: &str) -> Session {
        match parse(q) {
            Request::Scene(s) => Session::new(&s),
            other => panic!("{q}: {other:?}"),
        }
    }

    /// A clock that moves 1 ms per reading.
    fn ticking() -> impl Fn() -> f64 {
        let t = std::cell::Cell::new(0.0);
        move || {
            t.set(t.get() + 1.0);
            t.get()
        }
    }

    #[test]
    fn a_long_shared_link_is_replayed_in_slices_with_progress() {
        let mut s = session("?scene=stability&steps=500");
        assert_eq!(s.run.steps(), 0);
        assert!(s.query(false).contains("steps=500"));
        let clock = ticking();
        let f = s.frame(&clock, 50.0);
        assert!(
            s.run.steps() > 0 && s.run.steps() < 500,
            "{}",
            s.run.steps()
        );
        let (label, done) = f.progress.expect("progress while replaying");
        assert!(
            label.contains("of 500") && done > 0.0 && done < 1.0,
            "{label} {done}"
        );
        while s.replaying() {
            s.frame(&clock, 50.0);
        }
        assert_eq!(s.run.steps(), 500);
        assert!(s.query(false).contains("steps=500"));
    }

    #[test]
    fn the_frame_after_background_work_ends_draws_the_result() {
        let mut s = session("?scene=roundoff&t_final=0.3");
        let clock = ticking();
        let mut last = s.frame(&clock, 50.0);
        assert!(
            last.progress.is_some(),
            "the U-curve sweep runs in the background"
        );
        while last.progress.is_some() {
            last = s.frame(&clock, 50.0);
        }
        assert!(last.redraw, "the finished sweep is drawn");
        assert!(!s.frame(&clock, 50.0).redraw, "then nothing changes");
    }

    #[test]
    fn a_corrected_value_is_said_on_load_and_after_a_change() {
        let q = "?scene=md&cells=2&rc=2.5";
        let Request::Scene(req) = parse(q) else {
            panic!("{q}")
        };
        let s = Session::new(&req);
        let notices = s.opening_notices(&req).join("\n");
        assert!(notices.contains("rc"), "{notices}");
        assert!(s
            .query(false)
            .contains(&format!("rc={}", s.run.params.number("rc"))));
        assert!(s.run.params.number("rc") < 2.5);
        let mut s = session("?scene=md");
        let out = s.apply(Command::Set(vec![("cells".into(), "2".into())]));
        assert!(out.notices.iter().any(|n| n.contains("rc")), "{out:?}");
    }

    #[test]
    fn play_is_refused_in_a_still_view_with_the_reason() {
        let mut s = session("?scene=remeshing&view=kernels");
        let why = s.why_not_play().expect("the kernels view does not move");
        let out = s.apply(Command::Play);
        assert!(!s.playing);
        assert!(
            out.notices[0].contains("Play does nothing in this view"),
            "{out:?} {why}"
        );
    }

    #[test]
    fn every_command_path_updates_the_url() {
        let mut s = session("?scene=stability");
        assert!(s.apply(Command::Step(1)).url);
        assert!(s.query(false).contains("steps=1"));
        let out = s.apply(Command::Set(vec![("dt".into(), "1e9".into())]));
        assert!(out.url && out.notices[0].contains("set to 10"), "{out:?}");
        assert!(s.query(false).contains("dt=10"));
        let out = s.apply(Command::Speed("abc".into()));
        assert!(out.notices[0].contains("speed: 'abc'"), "{out:?}");
    }

    #[test]
    fn a_diverged_run_does_not_play_and_says_reset() {
        let mut s = session("?scene=stability&scheme=euler&dt=3&alpha_re=-1&alpha_im=0");
        s.apply(Command::Step(20_000));
        assert!(
            s.run.divergence_message().is_some(),
            "expected a divergence"
        );
        let out = s.apply(Command::Toggle);
        assert!(!s.playing);
        assert!(out.notices[0].contains("Press Reset"), "{out:?}");
        s.apply(Command::Reset);
        assert_eq!(s.run.steps(), 0);
        assert!(s.run.divergence_message().is_none());
    }
}
