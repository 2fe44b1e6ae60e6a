//! "Use this device": the browser's `deviceorientation` readings drive the main rotation. The
//! angles' convention is W3C's (<https://www.w3.org/TR/orientation-event/>): alpha, beta, gamma
//! turn intrinsically about z, x′, y″ of the device (x to the right of the screen, y to its top,
//! z out of it), from East-North-Up; the core converts them (`series::device`).

use rotlab_core::series::device::{W3C_CONVENTION, world_from_device};

use super::SeriesLab;
use crate::platform;
use crate::state::{AppState, Edit, Gesture, Target};

/// How often the panel looks for a new reading while listening (browsers send 60 a second).
const POLL: std::time::Duration = std::time::Duration::from_millis(30);

/// The toggle's fill (the amber of the gimbal warning: the demo is about the lock).
const DEVICE_BUTTON: egui::Color32 = crate::palette::GIMBAL_NEAR;

/// The device toggle and the last reading.
#[derive(Debug, Default)]
pub struct Device {
    /// Listening to the device.
    pub on: bool,
    /// The last alpha, beta, gamma (degrees).
    last: Option<[f64; 3]>,
    /// The pass the toggle was turned on in: the readings since are one undo entry.
    since: u64,
}

impl SeriesLab {
    pub(super) fn device_controls(&mut self, ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
        if !platform::device_available() && !self.device.on {
            ui.weak(
                "This device: the browser offers no DeviceOrientationEvent here (phones and \
                 tablets do).",
            );
            return None;
        }
        ui.strong("This device");
        let mut on = self.device.on;
        // A filled button, not a checkbox: the lecture demo's one control, easy to hit on a phone.
        let text = if on {
            "stop using this device"
        } else {
            "use this device"
        };
        if ui
            .add(
                egui::Button::new(egui::RichText::new(text).color(egui::Color32::BLACK))
                    .fill(DEVICE_BUTTON),
            )
            .on_hover_text("its orientation drives the body (iOS asks for permission first)")
            .clicked()
        {
            on = !on;
            if on {
                platform::device_start();
                self.device.since = ui.ctx().cumulative_pass_nr();
            } else {
                platform::device_stop();
                self.device.last = None;
            }
            self.device.on = on;
        }
        ui.label(
            "W3C's convention: alpha, beta, gamma turn about z, then the new x′, then the newest \
             y″ of the device (x right, y to the top of the screen, z out of it), starting from \
             East, North, Up: intrinsic Z-X′-Y″, rotlab's ZXY, R = Rz(α)·Rx(β)·Ry(γ). rotlab \
             reads its world x, y, z as East, North, Up and the body's axes as the device's. \
             Upright (beta = ±90°) is that convention's gimbal lock.",
        );
        ui.hyperlink_to(
            "W3C Device Orientation and Motion",
            "https://www.w3.org/TR/orientation-event/",
        );
        let mut edit = None;
        if self.device.on {
            if let Some([a, b, g]) = platform::device_take()
                && let Ok(r) = world_from_device(a, b, g)
            {
                self.device.last = Some([a, b, g]);
                edit = Some(Edit::Gesture(
                    Gesture::new("device orientation", self.device.since),
                    Target::Rotation(r),
                ));
            }
            ui.ctx().request_repaint_after(POLL);
            if let Some(e) = platform::device_error() {
                ui.colored_label(ui.visuals().error_fg_color, e);
            }
        }
        if let Some([a, b, g]) = self.device.last {
            ui.monospace(format!("W3C: alpha {a:.1}°, beta {b:.1}°, gamma {g:.1}°"));
            let conv = state.convention();
            let shown = state.euler_degrees();
            ui.monospace(format!(
                "rotlab {}: ({:.1}°, {:.1}°, {:.1}°)",
                conv.name(),
                shown[0],
                shown[1],
                shown[2]
            ));
        } else if self.device.on {
            ui.weak("waiting for the first reading…");
        }
        if state.convention() != W3C_CONVENTION
            && ui
                .button("Show the angles in W3C's convention (ZXY)")
                .clicked()
        {
            edit = edit.or(Some(Edit::Convention(W3C_CONVENTION)));
        }
        edit
    }
}
