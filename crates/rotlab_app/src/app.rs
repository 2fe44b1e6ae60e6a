//! The eframe application: owns the state, lays out the panel and the scene, applies edits.

use crate::labs::Labs;
use crate::scene::{self, OrbitCamera, SceneDesc};
use crate::state::{AppState, Edit, LabKind};
use crate::ui::{self, PanelState};

/// Below this window width the panel goes under the scene instead of beside it.
const NARROW_WIDTH: f32 = 700.0;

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
    /// Name of the graphics backend: "webgpu", "webgl2", "vulkan", … or "none".
    pub backend: String,
    ctx: egui::Context,
}

impl RotlabApp {
    /// Creates the app, its GPU resources, and applies an initial URL fragment (if any).
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, fragment: Option<&str>) -> Self {
        let backend = cc.wgpu_render_state.as_ref().map_or_else(
            || "none".to_owned(),
            |rs| {
                scene::init(rs);
                backend_name(rs.adapter.get_info().backend)
            },
        );
        let mut app = Self {
            state: AppState::default(),
            panel: PanelState::default(),
            labs: Labs::default(),
            camera: OrbitCamera::default(),
            message: None,
            frames: 0,
            backend,
            ctx: cc.egui_ctx.clone(),
        };
        if let Some(f) = fragment.filter(|f| !f.trim_start_matches('#').is_empty())
            && let Err(e) = app.state.apply_fragment(f)
        {
            app.message = Some(format!("URL fragment ignored: {e}"));
        }
        app
    }

    /// Applies a fragment from the JS API or a `hashchange`. The state is unchanged on error.
    ///
    /// # Errors
    /// What is wrong with the fragment, in words.
    pub fn set_fragment(&mut self, fragment: &str) -> Result<(), String> {
        let result = self.state.apply_fragment(fragment);
        self.ctx.request_repaint();
        result
    }

    /// The `rotlab.state()` object as JSON.
    #[must_use]
    pub fn state_json(&self) -> String {
        self.state.snapshot().to_json(&self.backend, self.state.lab)
    }

    fn keyboard(ui: &egui::Ui) -> Option<Edit> {
        ui.input_mut(|i| {
            let redo = egui::KeyboardShortcut::new(
                egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
                egui::Key::Z,
            );
            let undo = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND, egui::Key::Z);
            if i.consume_shortcut(&redo) {
                Some(Edit::Redo)
            } else if i.consume_shortcut(&undo) {
                Some(Edit::Undo)
            } else {
                None
            }
        })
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
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let snapshot = self.state.snapshot();
        let narrow = ui.available_width() < NARROW_WIDTH;
        let mut edit = Self::keyboard(ui);

        egui::Panel::top("top").show(ui, |ui| {
            edit = edit.or(top_bar(ui, &self.state));
        });

        let panel = if narrow {
            egui::Panel::bottom("panel")
                .resizable(true)
                .default_size(ui.available_height() * 0.5)
        } else {
            egui::Panel::left("panel")
                .resizable(true)
                .default_size(340.0)
        };
        panel.show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                if let Some(message) = &self.message {
                    ui.colored_label(ui.visuals().error_fg_color, message);
                }
                edit = edit.or(ui::panel(ui, &self.state, &snapshot, &mut self.panel));
            });
        });

        if let Some(lab) = self.state.lab {
            let side = if narrow {
                egui::Panel::bottom("lab")
            } else {
                egui::Panel::right("lab")
            };
            side.resizable(true).default_size(320.0).show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    edit = edit.or(self.labs.controls(ui, lab, &self.state));
                });
            });
        }

        egui::CentralPanel::default().show(ui, |ui| {
            let drawn = self
                .state
                .lab
                .is_some_and(|lab| self.labs.scene(ui, lab, &mut self.camera, &self.state));
            if !drawn {
                let desc = SceneDesc {
                    euler_angles: self
                        .panel
                        .shown_euler_degrees(&snapshot)
                        .map(f64::to_radians),
                    ..SceneDesc::new(self.state.world_from_body, snapshot.convention)
                };
                scene::show(ui, &mut self.camera, &desc);
            }
        });

        if let Some(edit) = edit {
            self.state.apply(edit);
            self.message = None;
            ui.ctx().request_repaint();
        }
        if self.labs.animating() {
            ui.ctx().request_repaint();
        }
        #[cfg(target_arch = "wasm32")]
        crate::web::write_fragment(&self.state.fragment());
        self.frames += 1;
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }
}

/// The menu bar: labs, undo/redo/reset.
fn top_bar(ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
    let mut edit = None;
    ui.horizontal(|ui| {
        ui.strong("rotlab");
        ui.separator();
        let current = state.lab.map_or("Labs: none", LabKind::name);
        egui::ComboBox::from_id_salt("lab")
            .selected_text(format!("Lab: {current}"))
            .show_ui(ui, |ui| {
                if ui.selectable_label(state.lab.is_none(), "none").clicked() {
                    edit = Some(Edit::Lab(None));
                }
                for lab in LabKind::ALL {
                    if ui
                        .selectable_label(state.lab == Some(lab), lab.name())
                        .clicked()
                    {
                        edit = Some(Edit::Lab(Some(lab)));
                    }
                }
            });
        ui.separator();
        if ui
            .add_enabled(state.can_undo(), egui::Button::new("Undo"))
            .on_hover_text("Ctrl+Z")
            .clicked()
        {
            edit = Some(Edit::Undo);
        }
        if ui
            .add_enabled(state.can_redo(), egui::Button::new("Redo"))
            .on_hover_text("Ctrl+Shift+Z")
            .clicked()
        {
            edit = Some(Edit::Redo);
        }
        if ui
            .button("Reset")
            .on_hover_text("back to the identity rotation")
            .clicked()
        {
            edit = Some(Edit::Reset);
        }
    });
    edit
}
