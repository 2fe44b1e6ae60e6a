//! Where the scene's labels go on screen: a label that would cover one already placed moves beside
//! it (see [`place_labels`]).

/// Where each label's centre goes: at its anchor `(centre, size)` unless that would overlap a
/// label placed before it (earlier labels win), else at the first of the nearby spots (above,
/// below, right, left, diagonally, then twice as far) that overlaps none and stays inside
/// `bounds`. When every spot overlaps something, the one that covers the least.
pub(super) fn place_labels(
    anchors: &[(egui::Pos2, egui::Vec2)],
    bounds: egui::Rect,
) -> Vec<egui::Pos2> {
    let mut placed: Vec<egui::Rect> = Vec::with_capacity(anchors.len());
    let mut centres = Vec::with_capacity(anchors.len());
    for &(anchor, size) in anchors {
        let covered = |centre: egui::Pos2| -> f32 {
            let r = ink(centre, size);
            placed
                .iter()
                .map(|p| {
                    let i = p.intersect(r);
                    if i.is_positive() { i.area() } else { 0.0 }
                })
                .sum()
        };
        let (dx, dy) = (size.x + 1.0, size.y * INK_HEIGHT + 1.0);
        let mut best = (anchor, covered(anchor));
        'search: for reach in [1.0, 2.0] {
            for (x, y) in [
                (0.0, -1.0),
                (0.0, 1.0),
                (1.0, 0.0),
                (-1.0, 0.0),
                (1.0, -1.0),
                (-1.0, -1.0),
                (1.0, 1.0),
                (-1.0, 1.0),
            ] {
                if best.1 == 0.0 {
                    break 'search;
                }
                let c = anchor + reach * egui::vec2(x * dx, y * dy);
                if !bounds.contains_rect(egui::Rect::from_center_size(c, size)) {
                    continue;
                }
                let cover = covered(c);
                if cover < best.1 {
                    best = (c, cover);
                }
            }
        }
        placed.push(ink(best.0, size));
        centres.push(best.0);
    }
    centres
}

/// The share of a label's line height its letters fill.
const INK_HEIGHT: f32 = 0.8;

/// What of a label centred at `centre` must not overlap another: the text's box without most of
/// the line's leading above and below the letters, so two labels on neighbouring lines do not
/// count as overlapping.
fn ink(centre: egui::Pos2, size: egui::Vec2) -> egui::Rect {
    egui::Rect::from_center_size(centre, size * egui::vec2(1.0, INK_HEIGHT))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_that_would_overlap_move_apart_and_a_lone_label_stays_put() {
        let bounds = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 300.0));
        let size = egui::vec2(60.0, 20.0);
        let at = egui::pos2(200.0, 150.0);
        // Five labels on one point, as near gimbal lock; one far away.
        let mut anchors = vec![(at, size); 5];
        anchors.push((egui::pos2(40.0, 30.0), size));
        let centres = place_labels(&anchors, bounds);
        assert_eq!(centres[0], at, "the first label keeps its place");
        assert_eq!(
            centres[5],
            egui::pos2(40.0, 30.0),
            "a lone label stays at its anchor"
        );
        let rects: Vec<_> = centres.iter().map(|&c| ink(c, size)).collect();
        for (i, a) in rects.iter().enumerate() {
            let whole = egui::Rect::from_center_size(centres[i], size);
            assert!(
                bounds.contains_rect(whole),
                "label {i} left the scene: {whole:?}"
            );
            for (j, b) in rects.iter().enumerate().skip(i + 1) {
                assert!(!a.intersects(*b), "labels {i} and {j} overlap: {a:?} {b:?}");
            }
        }
        // Each moved label stays near its anchor.
        for c in &centres[..5] {
            assert!(
                (*c - at).length() < 3.0 * size.x,
                "{c:?} is far from {at:?}"
            );
        }
    }

    #[test]
    fn a_label_with_no_free_spot_keeps_its_anchor() {
        // A scene just the label's size: every other spot leaves it.
        let size = egui::vec2(30.0, 10.0);
        let bounds = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
        let centres = place_labels(&[(bounds.center(), size); 2], bounds);
        assert_eq!(centres, vec![bounds.center(); 2]);
    }

    #[test]
    fn a_crowded_label_goes_where_it_covers_the_least() {
        // A row of three wide labels fills the scene; a small fourth one on the middle one has
        // no free spot, and the spot twice its width to the right covers the least of them.
        let wide = egui::vec2(30.0, 10.0);
        let small = egui::vec2(10.0, 10.0);
        let bounds = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(100.0, 26.0));
        let at = |x: f32| egui::pos2(x, 13.0);
        let anchors = [
            (at(50.0), wide),
            (at(81.0), wide),
            (at(19.0), wide),
            (at(40.0), small),
        ];
        let centres = place_labels(&anchors, bounds);
        assert_eq!(
            &centres[..3],
            &[at(50.0), at(81.0), at(19.0)],
            "the row fits as it is"
        );
        // At its anchor it would cover 10 × 8 of the middle label; there only 8 × 8 and 1 × 8.
        assert_eq!(centres[3], at(62.0));
    }
}
