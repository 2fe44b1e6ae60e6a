//! A play/pause clock for the labs that animate.

/// A play clock over `0..=end` (in the lab's own time unit, `speed` units per second).
#[derive(Debug, Clone)]
pub struct Player {
    /// The current time.
    pub t: f64,
    /// Whether it advances by itself.
    pub playing: bool,
    /// Time units per second.
    pub speed: f64,
    /// The end of the range (the start is 0).
    pub end: f64,
    /// Start again from 0 at the end (otherwise stop there).
    pub looping: bool,
}

impl Player {
    /// A paused clock at 0.
    #[must_use]
    pub fn new(end: f64, speed: f64) -> Self {
        Self {
            t: 0.0,
            playing: false,
            speed,
            end,
            looping: false,
        }
    }

    /// Play/pause, the time slider and the speed; `label` names the time.
    pub fn controls(&mut self, ui: &mut egui::Ui, label: &str) {
        ui.horizontal(|ui| {
            let text = if self.playing { "Pause" } else { "Play" };
            if ui.button(text).on_hover_text("Space").clicked() {
                self.toggle();
            }
            if ui
                .button("Restart")
                .on_hover_text("back to the start")
                .clicked()
            {
                self.t = 0.0;
            }
            ui.checkbox(&mut self.looping, "loop");
        });
        let slider = ui.add(egui::Slider::new(&mut self.t, 0.0..=self.end).text(label));
        if slider.dragged() {
            self.playing = false;
        }
        ui.add(
            egui::Slider::new(&mut self.speed, 0.05..=2.0)
                .text("speed (per s)")
                .logarithmic(true),
        );
    }

    /// Play or pause; playing from the end starts again from 0.
    pub fn toggle(&mut self) {
        if !self.playing && self.t >= self.end {
            self.t = 0.0;
        }
        self.playing = !self.playing;
    }

    /// Pauses and jumps to the next (or previous) whole time unit: the next step or keyframe.
    pub fn step(&mut self, forward: bool) {
        self.playing = false;
        let t = if forward {
            (self.t + 1e-9).floor() + 1.0
        } else {
            (self.t - 1e-9).ceil() - 1.0
        };
        self.t = t.clamp(0.0, self.end);
    }

    /// Advances by this frame's time step while playing.
    pub fn advance(&mut self, ui: &egui::Ui) {
        if !self.playing {
            return;
        }
        let dt = f64::from(ui.input(|i| i.stable_dt)).min(0.1);
        self.t += dt * self.speed;
        if self.t >= self.end {
            if self.looping {
                self.t = 0.0;
            } else {
                self.t = self.end;
                self.playing = false;
            }
        }
    }
}
