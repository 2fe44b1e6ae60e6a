//! A small line chart on egui's painter (`egui_plot` has no release for egui 0.37 here).

use crate::palette;
use egui::{Color32, Pos2, Rect, Stroke, Vec2};

/// One curve of a chart: name, colour, points (x, y).
pub type Series<'a> = (&'a str, Color32, Vec<(f64, f64)>);

/// A small line chart of `series` (name, colour, points (x, y)) over x ∈ `x_range`, with a
/// vertical cursor at `cursor`.
pub fn chart(
    ui: &egui::Ui,
    rect: Rect,
    title: &str,
    x_range: (f64, f64),
    series: &[Series<'_>],
    cursor: f64,
) {
    let painter = ui.painter_at(rect);
    let light = !ui.visuals().dark_mode;
    let ink = |c: Color32| palette::on_theme(c, light);
    painter.rect_filled(rect, 4.0, ink(palette::CHART_FILL));
    let small = egui::FontId::proportional(12.0);
    // The title at the top left, the legend at the top right; when they do not fit side by side
    // (a narrow chart, lecture mode) the legend takes a row of its own under the title.
    let title = painter.layout(
        title.to_owned(),
        egui::FontId::proportional(13.0),
        ink(palette::LAB_TITLE),
        rect.width() - 16.0,
    );
    let legend: Vec<_> = series
        .iter()
        .map(|(name, color, _)| {
            painter.layout_no_wrap((*name).to_owned(), small.clone(), ink(*color))
        })
        .collect();
    let legend_width: f32 = legend.iter().map(|g| g.size().x + 14.0).sum();
    let beside = title.size().x + 16.0 + legend_width + 12.0 <= rect.width();
    let legend_y = if beside {
        rect.min.y + 6.0
    } else {
        rect.min.y + 6.0 + title.size().y
    };
    let top = legend_y - rect.min.y + legend.first().map_or(0.0, |g| g.size().y) + 6.0;
    painter.galley(rect.min + Vec2::new(8.0, 4.0), title, Color32::PLACEHOLDER);
    let plot = Rect::from_min_max(
        rect.min + Vec2::new(48.0, top.max(24.0)),
        rect.max - Vec2::new(12.0, 22.0),
    );
    let y_max = series
        .iter()
        .flat_map(|(_, _, pts)| pts.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-9)
        * 1.1;
    let (x0, x1) = x_range;
    let to_screen = |x: f64, y: f64| {
        let u = ((x - x0) / (x1 - x0)) as f32;
        let v = (y / y_max) as f32;
        Pos2::new(
            plot.min.x + u * plot.width(),
            plot.max.y - v.clamp(0.0, 1.0) * plot.height(),
        )
    };
    let axis = Stroke::new(1.0, ink(palette::CHART_AXIS));
    painter.line_segment([plot.left_bottom(), plot.right_bottom()], axis);
    painter.line_segment([plot.left_bottom(), plot.left_top()], axis);
    let grey = ink(palette::CHART_TEXT);
    for k in 0..=2 {
        let y = y_max * f64::from(k) / 2.0;
        let p = to_screen(x0, y);
        painter.text(
            p - Vec2::new(4.0, 0.0),
            egui::Align2::RIGHT_CENTER,
            format!("{y:.0}"),
            small.clone(),
            grey,
        );
    }
    x_ticks(&painter, plot, x_range, &small, grey);
    let mut legend_x = rect.max.x - 12.0;
    for ((_, color, points), galley) in series.iter().zip(legend).rev() {
        let line: Vec<Pos2> = points
            .iter()
            .filter(|p| p.1.is_finite())
            .map(|&(x, y)| to_screen(x, y))
            .collect();
        let color = ink(*color);
        painter.add(egui::Shape::line(line, Stroke::new(2.0, color)));
        legend_x -= galley.size().x;
        painter.galley(Pos2::new(legend_x, legend_y), galley, color);
        legend_x -= 14.0;
    }
    let c = to_screen(cursor, 0.0).x;
    painter.line_segment(
        [Pos2::new(c, plot.min.y), Pos2::new(c, plot.max.y)],
        Stroke::new(1.0, ink(palette::LAB_CAPTION)),
    );
}

/// As many ticks on the x axis of `plot` (up to five) as fit without touching; the last one ends
/// at the plot's end, so it stays inside the chart.
fn x_ticks(
    painter: &egui::Painter,
    plot: Rect,
    (x0, x1): (f64, f64),
    font: &egui::FontId,
    color: Color32,
) {
    let tick_text = |x: f64| format!("{x:.2}");
    let widest = [x0, x1]
        .iter()
        .map(|&x| {
            painter
                .layout_no_wrap(tick_text(x), font.clone(), color)
                .size()
                .x
        })
        .fold(0.0_f32, f32::max);
    let intervals = (1..=4_u8)
        .rev()
        .find(|&n| plot.width() / f32::from(n) >= widest + 8.0)
        .unwrap_or(1);
    for k in 0..=intervals {
        let u = f64::from(k) / f64::from(intervals);
        let align = if k == intervals {
            egui::Align2::RIGHT_TOP
        } else {
            egui::Align2::CENTER_TOP
        };
        painter.text(
            Pos2::new(plot.min.x + u as f32 * plot.width(), plot.max.y + 3.0),
            align,
            tick_text(x0 + (x1 - x0) * u),
            font.clone(),
            color,
        );
    }
}
