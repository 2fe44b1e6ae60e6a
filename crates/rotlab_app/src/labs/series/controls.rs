//! The series lab's side panel: the source (examples, paste box, file drop), the columns, the
//! cleaning passes with their reports, the replay clock, the export, and the device.

use std::sync::Arc;

use rotlab_core::EulerConvention;
use rotlab_core::series::{Kind, Mapping, TimeColumn, export};
use rotlab_core::text::QuatOrder;

use super::{EXAMPLES, LOCK_WITHIN_DEGREES, SeriesLab};
use crate::labs::common;
use crate::state::{AppState, Edit};

/// How many row errors the panel lists (the count is always shown).
const ERRORS_SHOWN: usize = 5;
/// Rows and columns of the preview.
const PREVIEW: (usize, usize) = (5, 10);

/// The orientation kinds a user can choose, in the combo box's order.
const KINDS: [(&str, Kind); 6] = [
    ("quaternion w, x, y, z", Kind::Quaternion(QuatOrder::Wxyz)),
    ("quaternion x, y, z, w", Kind::Quaternion(QuatOrder::Xyzw)),
    (
        "Euler angles",
        Kind::Euler {
            convention: EulerConvention::NOTES_XYZ,
            degrees: true,
        },
    ),
    ("matrix row by row", Kind::Matrix { row_major: true }),
    ("matrix column by column", Kind::Matrix { row_major: false }),
    ("rotation vector (rad)", Kind::RotationVector),
];

fn kind_index(kind: Kind) -> usize {
    KINDS
        .iter()
        .position(|(_, k)| {
            std::mem::discriminant(k) == std::mem::discriminant(&kind) && {
                match (k, kind) {
                    (Kind::Quaternion(a), Kind::Quaternion(b)) => *a == b,
                    (Kind::Matrix { row_major: a }, Kind::Matrix { row_major: b }) => *a == b,
                    _ => true,
                }
            }
        })
        .unwrap_or(0)
}

impl SeriesLab {
    pub fn controls(&mut self, ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
        let mut edit = None;
        if self.pump() {
            ui.ctx().request_repaint();
        }
        self.derive(state.convention());
        ui.heading("Recorded orientation data");
        ui.label(
            "Replay a recording: an IMU log, a flight record, a robot's tf echo. Drop a file on \
             the page, paste text below, or load an example.",
        );
        // Where the browser has the sensor (a phone), its toggle comes first.
        let device_first = crate::platform::device_available() || self.device.on;
        if device_first {
            edit = self.device_controls(ui, state);
            ui.separator();
        }
        self.source(ui);
        if let Some((p, rows)) = self.progress() {
            ui.add(
                egui::ProgressBar::new(p)
                    .show_percentage()
                    .text(format!("reading… {rows} rows")),
            );
        }
        if let Some(e) = &self.error {
            ui.colored_label(ui.visuals().error_fg_color, e);
        }
        if self.loaded.is_some() {
            ui.separator();
            self.summary(ui);
            ui.separator();
            self.columns(ui);
            ui.separator();
            self.cleaning(ui);
            ui.separator();
            edit = edit.or(self.replay(ui, state));
            ui.separator();
            self.export(ui);
        }
        if !device_first {
            ui.separator();
            edit = edit.or(self.device_controls(ui, state));
        }
        edit
    }

    fn source(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Load example:");
            for (name, text) in EXAMPLES {
                let label = name.trim_end_matches(".csv");
                if ui
                    .button(label)
                    .on_hover_text(format!("assets/series/{name}"))
                    .clicked()
                {
                    self.start(Arc::new(text.to_owned()), name.to_owned(), None);
                }
            }
        });
        ui.add(
            egui::TextEdit::multiline(&mut self.paste)
                .desired_rows(3)
                .desired_width(f32::INFINITY)
                .code_editor()
                .hint_text("t,w,x,y,z\n0,1,0,0,0\n…  (CSV, TSV, spaces, JSON lines)"),
        )
        .accessible_name("series text");
        if ui
            .add_enabled(
                !self.paste.trim().is_empty(),
                egui::Button::new("Load pasted text"),
            )
            .clicked()
        {
            self.start(Arc::new(self.paste.clone()), "pasted text".to_owned(), None);
        }
    }

    fn summary(&self, ui: &mut egui::Ui) {
        let Some(loaded) = &self.loaded else {
            return;
        };
        let import = &loaded.import;
        ui.strong(format!(
            "{}: {} rows, {:.3} s ({})",
            loaded.name,
            import.series.len(),
            import.series.duration(),
            import.format.name()
        ));
        ui.label(import.mapping.describe());
        for note in &import.notes {
            ui.weak(note);
        }
        if import.error_count > 0 {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!(
                    "{} rows could not be read (the others are kept):",
                    import.error_count
                ),
            );
            for e in import.errors.iter().take(ERRORS_SHOWN) {
                ui.colored_label(ui.visuals().error_fg_color, &e.message);
            }
        }
    }

    /// The preview of the first rows and the mapping's combo boxes.
    fn columns(&mut self, ui: &mut egui::Ui) {
        let Some(loaded) = &self.loaded else {
            return;
        };
        let Some(mapping) = &mut self.mapping else {
            return;
        };
        let import = &loaded.import;
        ui.strong("Columns");
        let roles = roles(mapping);
        egui::ScrollArea::horizontal()
            .id_salt("series-preview")
            .show(ui, |ui| {
                egui::Grid::new("series-preview-grid")
                    .striped(true)
                    .show(ui, |ui| {
                        let n = import.columns.min(PREVIEW.1);
                        for c in 0..n {
                            let role = roles.get(c).cloned().flatten().unwrap_or_default();
                            let name = import
                                .header
                                .as_ref()
                                .and_then(|h| h.get(c).cloned())
                                .unwrap_or_else(|| format!("{}", c + 1));
                            ui.monospace(if role.is_empty() {
                                name
                            } else {
                                format!("{name} → {role}")
                            });
                        }
                        ui.end_row();
                        for row in import.preview.iter().take(PREVIEW.0) {
                            for field in row.iter().take(n) {
                                ui.monospace(field);
                            }
                            ui.end_row();
                        }
                    });
            });
        let changed = time_row(ui, mapping) | kind_row(ui, mapping);
        let differs = Some(&import.mapping) != self.mapping.as_ref();
        let kept = loaded.text.is_some();
        if changed || differs {
            let apply = ui.add_enabled(
                differs && kept,
                egui::Button::new("Read again with these columns"),
            );
            if !kept {
                ui.weak("a recording this large is not kept as text: drop or paste it again");
            }
            if apply.clicked()
                && let (Some(loaded), Some(m)) = (&self.loaded, self.mapping.clone())
                && let Some(text) = &loaded.text
            {
                let (text, name) = (Arc::clone(text), loaded.name.clone());
                self.start(text, name, Some(m));
            }
        }
    }

    fn cleaning(&mut self, ui: &mut egui::Ui) {
        ui.strong("Clean (each pass can be turned off again)");
        let Some(d) = self.loaded.as_ref().and_then(|l| l.derived.as_ref()) else {
            return;
        };
        let report = d.report.clone();
        let jumps = d.jumps;
        ui.checkbox(&mut self.passes.renormalise, "renormalise the quaternions");
        ui.weak(format!(
            "worst norm error |‖q‖ − 1| = {:.2e}{}",
            report.worst_norm_error,
            if report.renormalised { ", now 1" } else { "" }
        ));
        ui.checkbox(
            &mut self.passes.sign,
            "sign continuity (−q where q·q_prev < 0)",
        );
        ui.weak(match report.flips {
            Some(f) => format!(
                "{} sign switches in the recording; {f} rows flipped",
                report.switches
            ),
            None => format!("{} sign switches in the recording", report.switches),
        });
        ui.checkbox(&mut self.unwrap, "unwrap the Euler angles (no ±180° jumps)");
        ui.weak(if self.unwrap {
            format!("{jumps} jumps of 360° removed from the chart")
        } else {
            "angles in their principal ranges".to_owned()
        });
        let gaps = &report.gaps;
        if gaps.gaps.is_empty() {
            ui.weak(format!(
                "no gaps in time (median step {:.4} s)",
                gaps.median_step
            ));
        } else {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!(
                    "{} gaps flagged (steps ≥ {} × the median {:.4} s, or not forward):",
                    gaps.gaps.len(),
                    rotlab_core::series::clean::GAP_FACTOR,
                    gaps.median_step
                ),
            );
            for g in gaps.gaps.iter().take(ERRORS_SHOWN) {
                ui.weak(format!(
                    "  {:.3} s long at t = {:.3} s (row {})",
                    g.length,
                    g.start,
                    g.row + 1
                ));
            }
        }
    }

    fn replay(&mut self, ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
        ui.strong("Replay");
        self.player.controls(ui, "t (s)");
        let now = self.now()?;
        let conv = state.convention();
        let e = now.to_euler(conv);
        ui.monospace(format!("q = {}", common::quat_text(&now, 4)));
        ui.monospace(format!(
            "{} = ({:.1}°, {:.1}°, {:.1}°)",
            conv.name(),
            e.angles[0].to_degrees(),
            e.angles[1].to_degrees(),
            e.angles[2].to_degrees()
        ));
        let margin = e.gimbal.margin.to_degrees();
        if margin < LOCK_WITHIN_DEGREES {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("{margin:.1}° from the gimbal lock of {}", conv.name()),
            );
        }
        ui.button("Show this moment in the main view")
            .on_hover_text("sets the main rotation")
            .clicked()
            .then_some(Edit::Rotation(now))
    }

    fn export(&mut self, ui: &mut egui::Ui) {
        let Some((loaded, d)) = self
            .loaded
            .as_ref()
            .and_then(|l| Some((l, l.derived.as_ref()?)))
        else {
            return;
        };
        if ui
            .button("Export cleaned CSV")
            .on_hover_text("t_s,w,x,y,z with every digit: reads back to the same series")
            .clicked()
        {
            let cleaned = d.cleaning.apply(&loaded.import.series);
            let text = export::to_csv(&cleaned);
            crate::platform::save_text(&text, "rotlab-series.csv");
            self.exported = Some(format!(
                "saved rotlab-series.csv ({} rows, {} bytes)",
                cleaned.len(),
                text.len()
            ));
        }
        if let Some(note) = &self.exported {
            ui.weak(note);
        }
    }
}

/// The time column's unit and number; whether it changed.
fn time_row(ui: &mut egui::Ui, mapping: &mut Mapping) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        let label = ui.label("time:");
        let (mut unit, mut column) = match mapping.time {
            TimeColumn::RowIndex => (0, 0),
            TimeColumn::Seconds(c) => (1, c),
            TimeColumn::Millis(c) => (2, c),
        };
        let units = ["none (row index)", "seconds", "milliseconds"];
        egui::ComboBox::from_id_salt("series-time")
            .selected_text(units[unit])
            .show_ui(ui, |ui| {
                for (k, u) in units.iter().enumerate() {
                    changed |= ui.selectable_value(&mut unit, k, *u).changed();
                }
            })
            .response
            .labelled_by(label.id);
        if unit > 0 {
            let mut shown = column + 1;
            changed |= ui
                .add(
                    egui::DragValue::new(&mut shown)
                        .range(1..=64)
                        .prefix("column "),
                )
                .changed();
            column = shown - 1;
        }
        mapping.time = match unit {
            0 => TimeColumn::RowIndex,
            1 => TimeColumn::Seconds(column),
            _ => TimeColumn::Millis(column),
        };
    });
    changed
}

/// The orientation columns' kind (and convention and unit) and first column; whether it changed.
fn kind_row(ui: &mut egui::Ui, mapping: &mut Mapping) -> bool {
    let mut changed = false;
    ui.horizontal_wrapped(|ui| {
        let label = ui.label("orientation:");
        let mut k = kind_index(mapping.kind);
        let before = k;
        egui::ComboBox::from_id_salt("series-kind")
            .selected_text(KINDS[k].0)
            .show_ui(ui, |ui| {
                for (i, (name, _)) in KINDS.iter().enumerate() {
                    ui.selectable_value(&mut k, i, *name);
                }
            })
            .response
            .labelled_by(label.id);
        let mut first = mapping.columns.first().copied().unwrap_or(0) + 1;
        let moved = ui
            .add(
                egui::DragValue::new(&mut first)
                    .range(1..=64)
                    .prefix("from column "),
            )
            .changed();
        let mut kind = if k == before {
            mapping.kind
        } else {
            KINDS[k].1
        };
        if let Kind::Euler {
            convention,
            degrees,
        } = &mut kind
        {
            let in_label = ui.label("convention");
            egui::ComboBox::from_id_salt("series-convention")
                .selected_text(convention.name())
                .show_ui(ui, |ui| {
                    for c in EulerConvention::ALL {
                        changed |= ui.selectable_value(convention, c, c.name()).changed();
                    }
                })
                .response
                .labelled_by(in_label.id);
            changed |= ui.checkbox(degrees, "degrees").changed();
        }
        if k != before || moved {
            *mapping = Mapping::consecutive(mapping.time, kind, first - 1);
            changed = true;
        } else {
            mapping.kind = kind;
        }
    });
    changed
}

/// What each column holds under `mapping`: `t`, `w`, `x`, …
fn roles(mapping: &Mapping) -> Vec<Option<String>> {
    let names = mapping.kind.component_names();
    let mut roles: Vec<Option<String>> = Vec::new();
    let mut put = |c: usize, name: String| {
        if roles.len() <= c {
            roles.resize(c + 1, None);
        }
        roles[c] = Some(name);
    };
    match mapping.time {
        TimeColumn::RowIndex => {}
        TimeColumn::Seconds(c) => put(c, "t (s)".to_owned()),
        TimeColumn::Millis(c) => put(c, "t (ms)".to_owned()),
    }
    for (&c, name) in mapping.columns.iter().zip(names) {
        put(c, name);
    }
    roles
}
