//! Where the scene's labels go on screen: a label that would cover one already placed moves beside
//! it (see [`place_labels_among`]).

/// Where each label's centre goes: at its anchor `(centre, size)` unless that would overlap a
/// label placed before it (earlier labels win), else at the first of the nearby spots (above,
/// below, right, left, diagonally, then two, three and four times as far) that overlaps none and stays inside
/// `bounds`. When every spot overlaps something, the one that covers the least.
#[cfg(test)]
fn place_labels(anchors: &[(egui::Pos2, egui::Vec2)], bounds: egui::Rect) -> Vec<egui::Pos2> {
    place_labels_among(anchors, bounds, &mut Vec::with_capacity(anchors.len()))
        .into_iter()
        .map(|(centre, _)| centre)
        .collect()
}

/// `place_labels` (the tests' name for it with nothing placed yet) around texts already there (`placed`, their letters' rectangles, which wins),
/// adding the new labels' rectangles to `placed`. A label whose anchor would put it partly outside
/// `bounds` is first moved inside (an axis letter at the scene's edge). Each centre comes with
/// whether it is free (overlaps nothing placed).
pub fn place_labels_among(
    anchors: &[(egui::Pos2, egui::Vec2)],
    bounds: egui::Rect,
    placed: &mut Vec<egui::Rect>,
) -> Vec<(egui::Pos2, bool)> {
    let mut centres = Vec::with_capacity(anchors.len());
    for &(anchor, size) in anchors {
        let anchor = inside(anchor, size, bounds);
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
        // A step of at least MIN_STEP: a one-letter label next to a long title gets out of it.
        let (dx, dy) = (
            (size.x + 1.0).max(MIN_STEP),
            (size.y * INK_HEIGHT + 1.0).max(MIN_STEP),
        );
        let mut best = (anchor, covered(anchor));
        let inner = bounds.shrink(EDGE);
        'search: for reach in [1.0, 2.0, 3.0, 4.0] {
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
                if !inner.contains_rect(egui::Rect::from_center_size(c, size)) {
                    continue;
                }
                let cover = covered(c);
                if cover < best.1 {
                    best = (c, cover);
                }
            }
        }
        placed.push(ink(best.0, size));
        centres.push((best.0, best.1 == 0.0));
    }
    centres
}

/// `centre` moved the least so that a box of `size` about it lies in `bounds` (when it fits).
fn inside(centre: egui::Pos2, size: egui::Vec2, bounds: egui::Rect) -> egui::Pos2 {
    // Letters reach a little past their box (and a shadow a point further).
    let half = size / 2.0 + egui::Vec2::splat(EDGE);
    let clamp = |c: f32, lo: f32, hi: f32| if lo <= hi { c.clamp(lo, hi) } else { c };
    egui::pos2(
        clamp(centre.x, bounds.min.x + half.x, bounds.max.x - half.x),
        clamp(centre.y, bounds.min.y + half.y, bounds.max.y - half.y),
    )
}

/// The smallest step (points) the search for a free spot takes.
const MIN_STEP: f32 = 12.0;

/// How far (points) a label's box keeps from the scene's edge.
const EDGE: f32 = 5.0;

/// The share of a label's line height its letters fill.
const INK_HEIGHT: f32 = 0.95;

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
        // A row of three wide labels fills the scene's one free line (a scene as tall as a
        // label and its edge margins); a small fourth one on the middle one has no free spot.
        let wide = egui::vec2(30.0, 10.0);
        let small = egui::vec2(10.0, 10.0);
        let bounds = egui::Rect::from_min_max(egui::pos2(-10.0, 3.0), egui::pos2(110.0, 23.0));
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
        // At its anchor it would cover 10 points of the middle label's width; three steps (of
        // MIN_STEP) to the left only 5 of the left one's (two to the right: 6 and 3).
        assert_eq!(centres[3], at(4.0));
    }
}
