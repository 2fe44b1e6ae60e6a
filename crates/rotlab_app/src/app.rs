//! The eframe application: owns the state, lays out the panel and the scene, applies edits.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::chrome;
use crate::command::{self, Command};
use crate::labs::Labs;
use crate::platform;
use crate::scene::{self, OrbitCamera, SceneDesc};
use crate::state::{
    AppState, Colors, Edit, Edits, EmbedMode, FragmentError, GivenEuler, LabKind, Part, Preset,
    Snapshot, api,
};
use crate::ui::{self, PanelState};

/// How many frame times [`RotlabApp::frame_ms`] keeps.
pub const FRAME_HISTORY: usize = 2000;

/// Below this window width the panel goes under the scene instead of beside it.
const NARROW_WIDTH: f32 = 700.0;

/// Below this width (points) an open lab's controls and the panel's views share one drawer
/// beside the scene instead of a panel each on either side of it: at 1280×720 in lecture mode
/// (914 points) two panels left the scene a third of the width.
const DRAWER_WIDTH: f32 = 1100.0;

/// The share of the height (below the top bar) a phone's drawer takes at most: the scene keeps
/// the rest, at least 40 % of the screen.
const DRAWER_MAX_HEIGHT: f32 = 0.5;

/// The share of the width a drawer beside the scene takes at most.
const DRAWER_MAX_WIDTH: f32 = 0.4;

/// What the drawer of a lab (see [`DRAWER_WIDTH`]) shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum DrawerTab {
    /// The open lab's controls.
    #[default]
    Lab,
    /// The panel's views of the rotation.
    Views,
    /// Nothing: the scene takes the room; a button opens the drawer again.
    Closed,
}

/// How long frames keep coming for a requested screenshot that has not arrived (seconds).
const SCREENSHOT_WAIT_S: f64 = 10.0;

/// How long a confirmation ("Saved …", "Copied …") stays on screen (seconds).
const NOTICE_S: f64 = 3.0;

/// A "Save PNG" on its way: set `done` when eframe hands over the image, `saved` to its size.
struct PendingScreenshot {
    done: Arc<AtomicBool>,
    saved: Arc<std::sync::Mutex<Option<[usize; 2]>>>,
    until: f64,
}

/// The rotlab application.
pub struct RotlabApp {
    /// The single source of truth.
    pub state: AppState,
    panel: PanelState,
    labs: Labs,
    camera: OrbitCamera,
    /// A message about the last rejected input (URL fragment), shown at the top of the panel.
    pub message: Option<String>,
    /// Frames drawn so far (the JS API's `ready` waits for the first).
    pub frames: u64,
    /// CPU time of recent frames in milliseconds (eframe's measure of a whole frame: UI and
    /// painting), newest last, at most [`FRAME_HISTORY`]. Read by the benchmark.
    pub frame_ms: std::collections::VecDeque<f32>,
    /// Name of the graphics backend: "webgpu", "webgl2", "vulkan", … or "none".
    pub backend: String,
    /// Samples per pixel of the 3D scene: 4 on a GPU, 1 on a software rasteriser, 0 without one.
    pub msaa_samples: u32,
    /// The "?" overlay is open.
    pub show_help: bool,
    /// Dark theme (the default: it suits a projector and the scene).
    pub dark: bool,
    /// The welcome card of a first visit is shown (a link without a fragment, never before
    /// opened in this browser), until it is answered.
    pub welcome: bool,
    /// Where the scene was drawn last frame (for "Save PNG").
    scene_rect: egui::Rect,
    /// A requested screenshot that has not reached its callback yet: until then frames keep
    /// coming (eframe captures a frame later, and on WebGL2 the read-back completes only in a
    /// later frame's submit), for at most [`SCREENSHOT_WAIT_S`] after the request.
    screenshot: Option<PendingScreenshot>,
    /// The gimbal ring (angle index) the arrow keys turn, chosen with 1, 2, 3.
    selected_ring: Option<usize>,
    /// A confirmation shown over the scene until the time given (egui's clock, seconds).
    notice: Option<(String, f64)>,
    /// The scene's handles this frame: each one's id and a point that grabs it.
    handles: Vec<(String, egui::Pos2)>,
    /// The page's address bar (web), kept showing the state's fragment.
    address_bar: platform::AddressBar,
    /// What a lab's drawer shows when space is short.
    drawer: DrawerTab,
    ctx: egui::Context,
}

impl RotlabApp {
    /// Creates the app, its GPU resources, and applies an initial URL fragment (if any).
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, fragment: Option<&str>) -> Self {
        crate::fonts::install(&cc.egui_ctx);
        let (backend, msaa_samples) = cc.wgpu_render_state.as_ref().map_or_else(
            || ("none".to_owned(), 0),
            |rs| {
                let samples = scene::init(rs);
                (backend_name(rs.adapter.get_info().backend), samples)
            },
        );
        let mut app = Self {
            state: AppState::default(),
            panel: PanelState::default(),
            labs: Labs::default(),
            camera: OrbitCamera::default(),
            message: None,
            frames: 0,
            frame_ms: std::collections::VecDeque::with_capacity(FRAME_HISTORY),
            backend,
            msaa_samples,
            show_help: false,
            dark: true,
            welcome: false,
            scene_rect: egui::Rect::NOTHING,
            screenshot: None,
            selected_ring: None,
            notice: None,
            handles: Vec::new(),
            address_bar: platform::AddressBar::new(),
            drawer: DrawerTab::default(),
            ctx: cc.egui_ctx.clone(),
        };
        let fragment = fragment.filter(|f| !f.trim_start_matches('#').is_empty());
        app.welcome = fragment.is_none() && platform::first_visit();
        if let Some(f) = fragment
            && let Err(e) = app.set_fragment(f)
        {
            app.message = Some(format!("URL fragment ignored: {e}"));
        }
        app
    }

    /// Applies a fragment from the JS API or a `hashchange`. The state is unchanged on error.
    ///
    /// # Errors
    /// What is wrong with the fragment, in words.
    pub fn set_fragment(&mut self, fragment: &str) -> Result<(), FragmentError> {
        let edits = AppState::fragment_edits(fragment)?;
        if self.labs.series_info().is_none()
            && edits.iter().any(|e| matches!(e, Edit::SeriesTime(_)))
        {
            return Err(FragmentError::Option(
                "t: no recording is loaded (rotlab.loadSeries, or drop a file on the page)"
                    .to_owned(),
            ));
        }
        self.apply_all(edits);
        Ok(())
    }

    /// `rotlab.loadSeries(text, options)`: reads the recording now and opens the series lab
    /// (the text as one part of [`Self::load_series_begin`]).
    ///
    /// # Errors
    /// What could not be read, in words (nothing changes).
    pub fn load_series(&mut self, text: &str, options: Option<&str>) -> Result<(), String> {
        self.load_series_begin(options, Some(text.len()));
        self.load_series_part(text);
        self.load_series_end()
    }

    /// `rotlab.loadSeries` hands a long text over in parts, so that the wasm memory never holds
    /// it whole: this, then [`Self::load_series_part`] for each part (cut anywhere), then
    /// [`Self::load_series_end`]. `options` is the JSON of the JS options object; `total`, the
    /// text's length if known.
    pub fn load_series_begin(&mut self, options: Option<&str>, total: Option<usize>) {
        self.labs.load_series_begin(options, total);
    }

    /// The next part of the text handed over ([`Self::load_series_begin`]).
    pub fn load_series_part(&mut self, part: &str) {
        self.labs.load_series_part(part);
    }

    /// The end of the text handed over: the recording is read and the series lab opens.
    ///
    /// # Errors
    /// What could not be read, in words (nothing changes).
    pub fn load_series_end(&mut self) -> Result<(), String> {
        self.labs.load_series_end()?;
        self.apply_all([Edit::Lab(Some(LabKind::Series))]);
        Ok(())
    }

    /// `rotlab.handles()`: for every handle visible now, its id (`ring:0`, `ring:1`, `ring:2`:
    /// the rings of the convention's first, second and third angle; `body`; `axis`, the tip of
    /// u; `angle`, the end of the θ arc; `probe`, the tip of v in the apply lab; `pair:N`, the
    /// infer lab's "before" tips; `A:…`/`B:…`, the interp lab's A and B) and a point on it
    /// in CSS pixels from the page's top-left where a press grabs it, sorted by id.
    #[must_use]
    pub fn handles(&self) -> Vec<(String, [f32; 2])> {
        let zoom = self.ctx.zoom_factor();
        let mut out: Vec<(String, [f32; 2])> = self
            .handles
            .iter()
            .map(|(id, p)| (id.clone(), [p.x * zoom, p.y * zoom]))
            .collect();
        out.sort_by(|a, b| a.0.cmp(&b.0));
        out
    }

    /// Whether an open lab's animation plays (the app then asks for the next frame).
    #[must_use]
    pub fn animating(&self) -> bool {
        self.labs.animating()
    }

    /// [`Self::handles`] as the JSON array `rotlab.handles()` returns.
    #[must_use]
    pub fn handles_json(&self) -> String {
        #[derive(serde::Serialize)]
        struct Handle {
            id: String,
            x: f32,
            y: f32,
        }
        let handles: Vec<Handle> = self
            .handles()
            .into_iter()
            .map(|(id, [x, y])| Handle { id, x, y })
            .collect();
        serde_json::to_string(&handles).unwrap_or_else(|_| "[]".to_owned())
    }

    /// `rotlab.project([x, y, z])`: CSS pixels of a world point in the main scene, `None` when it
    /// is behind the camera or no scene is drawn.
    #[must_use]
    pub fn project(&self, world: [f64; 3]) -> Option<[f32; 2]> {
        let rect = self.scene_rect;
        if !rect.is_positive() {
            return None;
        }
        let uv = self
            .camera
            .matrices(rect.aspect_ratio())
            .project(glam::DVec3::from_array(world).as_vec3())?;
        let zoom = self.ctx.zoom_factor();
        Some([
            (rect.min.x + uv.x * rect.width()) * zoom,
            (rect.min.y + uv.y * rect.height()) * zoom,
        ])
    }

    /// A `hashchange`: applies the fragment and shows any error in the panel.
    pub fn hash_changed(&mut self, fragment: &str) {
        // The address bar now says something else: the next frame writes the state's fragment.
        self.address_bar.forget();
        self.message = self
            .set_fragment(fragment)
            .err()
            .map(|e| format!("URL fragment ignored: {e}"));
    }

    /// Applies a frame's edits in the order they were made, in one place.
    fn apply_all(&mut self, edits: impl IntoIterator<Item = Edit>) {
        let mut any = false;
        for edit in edits {
            if let Edit::SeriesTime(t) = edit {
                self.labs.set_series_time(t);
                any = true;
                continue;
            }
            // A lab opened without a rotation of its own (the menu, `lab=tour`) sets its preset
            // right after, in the same frame.
            let opened = match edit {
                Edit::Lab(Some(lab))
                | Edit::Preset(Preset {
                    lab: Some(Some(lab)),
                    rotation: None,
                    ..
                }) => Some(lab).filter(|&lab| self.state.lab() != Some(lab)),
                _ => None,
            };
            self.state.apply(edit);
            if let Some(preset) = opened.and_then(|lab| self.labs.opened(lab)) {
                self.state.apply(preset);
            }
            any = true;
        }
        if any {
            self.message = None;
            self.ctx.request_repaint();
        }
    }

    /// The `rotlab.state()` object as JSON.
    #[must_use]
    pub fn state_json(&self) -> String {
        let camera = [
            self.camera.yaw.to_degrees(),
            self.camera.pitch.to_degrees(),
            self.camera.distance,
        ]
        .map(f64::from);
        api::state_json(
            &self.state,
            &self.state.snapshot(),
            api::Surroundings {
                backend: &self.backend,
                build: platform::BUILD,
                camera,
                msaa: self.msaa_samples,
                welcome: self.welcome,
                series: self.labs.series_info(),
            },
        )
    }

    /// The central panel: the running lab's picture, or the 3D scene of the rotation.
    fn central_panel(&mut self, ui: &mut egui::Ui, snapshot: &Snapshot, edits: &mut Edits) {
        let frame = scene::unfilled(egui::Frame::central_panel(ui.style()));
        egui::CentralPanel::default().frame(frame).show(ui, |ui| {
            self.handles.clear();
            let drawn = self.state.lab().is_some_and(|lab| {
                self.labs.scene(
                    ui,
                    lab,
                    &mut self.camera,
                    &self.state,
                    edits,
                    &mut self.handles,
                )
            });
            if drawn {
                self.scene_rect = ui.max_rect();
            } else {
                let desc = SceneDesc {
                    euler_angles: snapshot.euler_degrees.map(f64::to_radians),
                    show_axis_angle: self.state.shows(Part::AxisAngle),
                    show_ghost: self.state.shows(Part::Ghost),
                    frame: snapshot.worlds.frame,
                    reading: snapshot.worlds.reading,
                    notes_notation: self.state.notation() == crate::state::Notation::Notes,
                    ..SceneDesc::new(self.state.world_from_body(), snapshot.convention)
                };
                let output =
                    scene::show_with_handles(ui, &mut self.camera, &desc, self.selected_ring);
                self.scene_rect = output.response.rect;
                edits.extend(ui::scene_edits(&output, snapshot));
                self.handles = output.handles;
                self.panel.set_body_dragging(output.body_held);
            }
        });
    }

    /// Carries out a command from the top bar or the keyboard; returns an edit to apply.
    fn run(&mut self, command: Command, edits: &mut Edits) {
        match command {
            Command::Edit(edit) => edits.push(edit),
            Command::ToggleLecture => edits.push(Edit::Lecture(!self.state.lecture())),
            Command::TogglePart(part) => edits.push(Edit::Show(part, !self.state.shows(part))),
            Command::ToggleHelp => self.show_help = !self.show_help,
            Command::CloseHelp => {
                self.show_help = false;
                self.selected_ring = None;
            }
            Command::SelectRing(i) => self.selected_ring = Some(i),
            Command::TurnRing(degrees) => {
                if self.selected_ring.is_none()
                    && let Some(lab) = self.state.lab()
                {
                    // No ring selected: a clicker's arrows step the open lab.
                    let step = if degrees > 0.0 {
                        Command::Next
                    } else {
                        Command::Previous
                    };
                    edits.extend(self.labs.command(lab, step));
                } else if let Some(i) = self.selected_ring {
                    let mut shown = self.state.euler_degrees();
                    let conv = self.state.convention();
                    shown[i] = ui::in_range(conv, i, shown[i] + degrees);
                    edits.push(Edit::Euler(GivenEuler {
                        convention: conv,
                        degrees: shown,
                    }));
                }
            }
            Command::ToggleTheme => self.dark = !self.dark,
            Command::ToggleFullscreen => platform::toggle_fullscreen(&self.ctx),
            Command::SavePng => {
                let (rect, ppp) = (self.scene_rect, self.ctx.pixels_per_point());
                let done = Arc::new(AtomicBool::new(false));
                let saved = Arc::new(std::sync::Mutex::new(None));
                self.screenshot = Some(PendingScreenshot {
                    done: Arc::clone(&done),
                    saved: Arc::clone(&saved),
                    until: self.ctx.input(|i| i.time) + SCREENSHOT_WAIT_S,
                });
                self.ctx.request_screenshot(move |image| {
                    let cropped = crate::export::crop(&image, rect, ppp);
                    if let Ok(mut size) = saved.lock() {
                        *size = Some(cropped.size);
                    }
                    crate::export::save_png(&cropped, "rotlab-scene.png");
                    done.store(true, Ordering::Relaxed);
                });
            }
            Command::CopyLink => {
                self.ctx
                    .copy_text(platform::share_link(&self.state.fragment()));
                self.notify("Copied the link to this view".to_owned());
            }
            Command::Next | Command::Previous | Command::PlayPause => {
                if let Some(lab) = self.state.lab() {
                    edits.extend(self.labs.command(lab, command));
                }
            }
        }
    }
}

impl RotlabApp {
    /// The windows over the page: the "?" overlay, and the welcome card of a first visit (its
    /// "Start the tour" opens the tour).
    fn windows(&mut self, ctx: &egui::Context, commands: &mut Vec<Command>) {
        if self.show_help {
            chrome::help_window(ctx, &mut self.show_help);
        }
        if self.welcome
            && self.state.embed().is_none()
            && let Some(start_tour) = chrome::welcome_card(ctx)
        {
            self.welcome = false;
            platform::remember_visit();
            if start_tour {
                commands.push(Command::Edit(Edit::Lab(Some(LabKind::Tour))));
            }
        }
    }

    /// The top bar, the panel of views and the open lab's controls (or, where space is short,
    /// one drawer for both: see [`DRAWER_WIDTH`]); an embed's compact panel.
    fn panels(
        &mut self,
        ui: &mut egui::Ui,
        narrow: bool,
        side_frame: egui::Frame,
        snapshot: &Snapshot,
        edits: &mut Edits,
        commands: &mut Vec<Command>,
    ) {
        let drawer = self.state.embed().is_none()
            && self.state.lab().is_some()
            && (narrow || ui.available_width() < DRAWER_WIDTH);
        match self.state.embed() {
            None if drawer => {
                egui::Panel::top("top").frame(side_frame).show(ui, |ui| {
                    commands.extend(chrome::top_bar(ui, &self.state));
                });
                self.drawer_panel(ui, narrow, side_frame, snapshot, edits);
            }
            None => {
                egui::Panel::top("top").frame(side_frame).show(ui, |ui| {
                    commands.extend(chrome::top_bar(ui, &self.state));
                });
                // Hidden (H, `&panel=0`), or with no view to show (`&views=none`): the scene
                // takes the room. A message about a refused link still shows.
                let panel_shown = self.state.shows(Part::Panel)
                    && (!self.state.views().names().is_empty() || self.message.is_some());
                let panel = if narrow {
                    egui::Panel::bottom("panel")
                        .resizable(true)
                        .default_size(ui.available_height() * DRAWER_MAX_HEIGHT)
                        .max_size(ui.available_height() * DRAWER_MAX_HEIGHT)
                } else {
                    egui::Panel::left("panel")
                        .resizable(true)
                        .default_size(340.0)
                };
                if panel_shown {
                    panel.frame(side_frame).show(ui, |ui| {
                        scene::over_backdrop(ui, |ui| {
                            let out = egui::ScrollArea::vertical().show(ui, |ui| {
                                if let Some(message) = &self.message {
                                    ui.colored_label(ui.visuals().error_fg_color, message);
                                }
                                ui::panel(ui, &self.state, snapshot, &mut self.panel, edits);
                            });
                            crate::layout_probe::scrolled(ui.ctx(), out.inner_rect, false);
                        });
                    });
                }
            }
            Some(EmbedMode::SceneOnly) => {}
            Some(_view) => {
                // Scene and one view: the panel, compact, under the scene.
                egui::Panel::bottom("panel")
                    .resizable(false)
                    .frame(side_frame)
                    .show(ui, |ui| {
                        ui::panel(ui, &self.state, snapshot, &mut self.panel, edits);
                    });
            }
        }

        if let Some(lab) = self.state.lab().filter(|_| !drawer) {
            let side = if narrow {
                egui::Panel::bottom("lab")
            } else {
                egui::Panel::right("lab")
            };
            side.resizable(true)
                .default_size(320.0)
                .frame(side_frame)
                .show(ui, |ui| {
                    scene::over_backdrop(ui, |ui| {
                        let out = egui::ScrollArea::vertical().show(ui, |ui| {
                            edits.extend(self.labs.controls(ui, lab, &self.state));
                        });
                        crate::layout_probe::scrolled(ui.ctx(), out.inner_rect, false);
                    });
                });
        }
    }

    /// The drawer of a lab where space is short: tabs for the lab's controls and the panel's
    /// views (or neither, the scene taking the room), at the bottom on a phone (at most
    /// [`DRAWER_MAX_HEIGHT`] of the height) and on the right otherwise.
    fn drawer_panel(
        &mut self,
        ui: &mut egui::Ui,
        narrow: bool,
        frame: egui::Frame,
        snapshot: &Snapshot,
        edits: &mut Edits,
    ) {
        let Some(lab) = self.state.lab() else {
            return;
        };
        let closed = self.drawer == DrawerTab::Closed;
        let panel = if narrow {
            let max = ui.available_height() * DRAWER_MAX_HEIGHT;
            egui::Panel::bottom("drawer")
                .resizable(!closed)
                .default_size(max)
                .max_size(max)
        } else {
            // The scene keeps most of the width too (a wide read-out must not widen the drawer).
            let max = ui.available_width() * DRAWER_MAX_WIDTH;
            egui::Panel::right("drawer")
                .resizable(!closed)
                .default_size(320.0_f32.min(max))
                .max_size(max)
        };
        panel.frame(frame).show(ui, |ui| {
            scene::over_backdrop(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    if closed {
                        if ui
                            .button("Show controls")
                            .on_hover_text("the lab's controls and the views of the rotation")
                            .clicked()
                        {
                            self.drawer = DrawerTab::Lab;
                        }
                        return;
                    }
                    ui.selectable_value(&mut self.drawer, DrawerTab::Lab, "Lab controls");
                    ui.selectable_value(&mut self.drawer, DrawerTab::Views, "Rotation views");
                    if ui
                        .button("Hide controls")
                        .on_hover_text("give the scene the whole room")
                        .clicked()
                    {
                        self.drawer = DrawerTab::Closed;
                    }
                });
                if self.drawer == DrawerTab::Closed {
                    return;
                }
                ui.separator();
                let out = egui::ScrollArea::vertical().show(ui, |ui| match self.drawer {
                    DrawerTab::Lab => edits.extend(self.labs.controls(ui, lab, &self.state)),
                    DrawerTab::Views => {
                        if let Some(message) = &self.message {
                            ui.colored_label(ui.visuals().error_fg_color, message);
                        }
                        ui::panel(ui, &self.state, snapshot, &mut self.panel, edits);
                    }
                    DrawerTab::Closed => {}
                });
                crate::layout_probe::scrolled(ui.ctx(), out.inner_rect, false);
            });
        });
    }

    /// Where the scene (or the open lab's view) was drawn in the last frame, in points.
    #[must_use]
    pub fn scene_rect(&self) -> egui::Rect {
        self.scene_rect
    }

    /// Shows `text` as a confirmation for [`NOTICE_S`] seconds.
    fn notify(&mut self, text: String) {
        let until = self.ctx.input(|i| i.time) + NOTICE_S;
        self.notice = Some((text, until));
    }

    /// The current confirmation, at the bottom of the scene; one more frame when it expires (an
    /// idle page draws no frames otherwise).
    fn show_notice(&mut self, ctx: &egui::Context) {
        let Some((text, until)) = &self.notice else {
            return;
        };
        let left = until - ctx.input(|i| i.time);
        if left <= 0.0 {
            self.notice = None;
            return;
        }
        let at = self.scene_rect.center_bottom() - egui::vec2(0.0, 16.0);
        egui::Area::new(egui::Id::unique("notice"))
            .fixed_pos(at)
            .pivot(egui::Align2::CENTER_BOTTOM)
            .order(egui::Order::Foreground)
            .interactable(false)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.label(text.as_str());
                });
            });
        ctx.request_repaint_after(std::time::Duration::from_secs_f64(left));
    }

    /// The confirmation shown now, if any (tests).
    #[must_use]
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_ref().map(|(t, _)| t.as_str())
    }
}

/// The name the JS API reports for a wgpu backend.
fn backend_name(backend: eframe::egui_wgpu::wgpu::Backend) -> String {
    use eframe::egui_wgpu::wgpu::Backend;
    match backend {
        Backend::BrowserWebGpu => "webgpu".to_owned(),
        Backend::Gl if cfg!(target_arch = "wasm32") => "webgl2".to_owned(),
        other => other.to_str().to_owned(),
    }
}

impl eframe::App for RotlabApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        if let Some(seconds) = frame.info().cpu_usage {
            if self.frame_ms.len() == FRAME_HISTORY {
                self.frame_ms.pop_front();
            }
            self.frame_ms.push_back(seconds * 1000.0);
        }
        chrome::apply_style(ui.ctx(), self.state.lecture(), self.dark);
        crate::palette::set_safe(ui.ctx(), self.state.colors() == Colors::Safe);
        // Panels are not filled by egui: one flat backdrop behind them all (see
        // `scene::paint_backdrop`).
        scene::paint_backdrop(ui.ctx(), ui.visuals().panel_fill);
        let side_frame = scene::unfilled(egui::Frame::side_top_panel(ui.style()));
        let snapshot = self.state.snapshot();
        let narrow = ui.available_width() < NARROW_WIDTH;
        let mut commands = command::pressed(ui);
        let mut edits = Edits::default();

        self.panels(ui, narrow, side_frame, &snapshot, &mut edits, &mut commands);
        self.central_panel(ui, &snapshot, &mut edits);
        self.windows(ui.ctx(), &mut commands);

        for command in commands {
            self.run(command, &mut edits);
        }
        if self.labs.take_dropped(ui.ctx()) {
            edits.push(Edit::Lab(Some(LabKind::Series)));
        }
        self.apply_all(edits.take());
        if let Some(pending) = &self.screenshot {
            let now = ui.input(|i| i.time);
            if pending.done.load(Ordering::Relaxed) || now > pending.until {
                let size = pending.saved.lock().ok().and_then(|s| *s);
                self.notify(size.map_or_else(
                    || "The scene could not be captured".to_owned(),
                    |[w, h]| format!("Saved rotlab-scene.png ({w}×{h} px)"),
                ));
                self.screenshot = None;
            } else {
                ui.ctx()
                    .request_repaint_after(std::time::Duration::from_millis(50));
            }
        }
        if self.labs.animating() {
            ui.ctx().request_repaint();
        }
        self.show_notice(ui.ctx());
        self.address_bar.sync(ui.ctx(), &self.state.fragment());
        self.frames += 1;
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }
}
