//! The speed_accuracy bench's charts, drawn with plotters.

use plotters::prelude::*;

use crate::SIZE;

/// One setting of the speed/accuracy study: its time and its error.
pub struct Point {
    pub group: &'static str,
    pub label: String,
    pub ms: f64,
    pub flip: f64,
}

/// The settings that no other beats on both time and error.
pub fn pareto(points: &[Point]) -> Vec<usize> {
    (0..points.len())
        .filter(|&i| {
            !points.iter().any(|q| {
                q.ms <= points[i].ms && q.flip <= points[i].flip && (q.ms < points[i].ms || q.flip < points[i].flip)
            })
        })
        .collect()
}

/// The chart's labels use DejaVu Sans from the system.
pub fn register_font() {
    let path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    let bytes = std::fs::read(path)
        .unwrap_or_else(|e| panic!("{path}: {e}; the charts' labels need it: apt-get install fonts-dejavu-core"));
    plotters::style::register_font("sans-serif", FontStyle::Normal, Box::leak(bytes.into_boxed_slice()))
        .unwrap_or_else(|_| panic!("{path} is not a font"));
}

fn save(buffer: &[u8], w: u32, h: u32, path: &std::path::Path) {
    let image = image::RgbImage::from_raw(w, h, buffer.to_vec()).expect("a full buffer");
    raystages::png::save(&image::DynamicImage::ImageRgb8(image).to_rgba8(), path).unwrap_or_else(|e| panic!("{e}"));
}

pub fn chart_speed_accuracy(points: &[Point], front: &[usize], path: &std::path::Path, adapter: &str) {
    let (w, h) = (1000, 700);
    let mut buffer = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (w, h)).into_drawing_area();
        root.fill(&WHITE).expect("draw");
        let (x0, x1) = bounds(points.iter().map(|p| p.ms));
        let (y0, y1) = bounds(points.iter().map(|p| p.flip));
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("Stage 10 combined, {SIZE}x{SIZE}: error against time ({adapter})"),
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (x0..x1).log_scale().with_key_points(decades(x0, x1)),
                (y0..y1).log_scale().with_key_points(decades(y0, y1)),
            )
            .expect("a chart");
        chart
            .configure_mesh()
            .x_desc("ms per frame; the converging window's ms since the view's first frame (log)")
            .y_desc("FLIP mean against the converged f64 reference (log)")
            .x_label_formatter(&|v| decade_label(*v))
            .y_label_formatter(&|v| decade_label(*v))
            .label_style(("sans-serif", 14))
            .draw()
            .expect("draw");
        let colors = [
            ("depth", BLUE),
            ("threshold", GREEN),
            ("samples", MAGENTA),
            ("method", RED),
            ("cpu", BLACK),
            ("converging", RGBColor(230, 120, 0)),
        ];
        // Every point's dot, in pixels, so that no label is put over one.
        let dots: Vec<(i32, i32)> = points.iter().map(|p| chart.backend_coord(&(p.ms, p.flip))).collect();
        let mut placed: Vec<Boxed> = dots.iter().map(|&(x, y)| (x - 5, y - 5, x + 5, y + 5)).collect();
        let mut labels = Vec::new();
        for (group, color) in colors {
            let series: Vec<&Point> = points.iter().filter(|p| p.group == group).collect();
            if group == "converging" {
                // A curve, frame after frame.
                chart
                    .draw_series(LineSeries::new(
                        series.iter().map(|p| (p.ms, p.flip)),
                        ShapeStyle::from(&color).stroke_width(2),
                    ))
                    .expect("draw");
            }
            let radius = if group == "converging" { 2 } else { 5 };
            chart
                .draw_series(
                    series
                        .iter()
                        .map(|p| Circle::new((p.ms, p.flip), radius, color.filled())),
                )
                .expect("draw")
                .label(group)
                .legend(move |(x, y)| Circle::new((x, y), 5, color.filled()));
            // Labels where they say something (the front, the CPU, the methods and the curve's
            // 1, 4, 16 and 64 frames), each where it overlaps no other label and no dot, or left out.
            let counted = ["1 frame", "4 frames", "16 frames", "64 frames"];
            for p in series.iter().filter(|p| {
                p.group == "cpu"
                    || p.group == "method"
                    || (p.group == "converging" && counted.contains(&p.label.as_str()))
                    || front.iter().any(|&i| std::ptr::eq(&points[i], **p))
            }) {
                let at = chart.backend_coord(&(p.ms, p.flip));
                if let Some(spot) = place_label(at, &p.label, &placed) {
                    placed.push(spot);
                    labels.push((p.label.clone(), (spot.0, spot.1), color));
                }
            }
        }
        let mut front: Vec<(f64, f64)> = front.iter().map(|&i| (points[i].ms, points[i].flip)).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(
                front,
                ShapeStyle::from(&BLACK.mix(0.5)).stroke_width(2),
            ))
            .expect("draw")
            .label("Pareto front")
            .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BLACK));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .expect("draw");
        for (label, at, color) in labels {
            root.draw(&Text::new(label, at, ("sans-serif", 13).into_font().color(&color)))
                .expect("draw");
        }
        root.present().expect("draw");
    }
    save(&buffer, w, h, path);
}

/// A box in pixels: left, top, right, bottom.
type Boxed = (i32, i32, i32, i32);

/// Where a label for the dot at `at` can stand clear of everything `placed`: right of the dot,
/// then left of it, each level with it, above or below, further out step by step. None when
/// no spot is free.
fn place_label(at: (i32, i32), label: &str, placed: &[Boxed]) -> Option<Boxed> {
    // DejaVu Sans at 13 px: about 7 px a character, 15 px a line.
    let (w, h) = (7 * label.chars().count() as i32, 15);
    let overlaps = |a: &Boxed, b: &Boxed| a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3;
    for dy in [-h / 2, -h - 2, 2, -2 * h - 4, h + 4] {
        for (dx, side) in [(8, 1), (-8 - w, -1)] {
            for step in 0..3 {
                let x = at.0 + dx + side * step * 12;
                let spot = (x, at.1 + dy, x + w, at.1 + dy + h);
                if !placed.iter().any(|b| overlaps(b, &spot)) {
                    return Some(spot);
                }
            }
        }
    }
    None
}

/// The far-sphere sweep: the share of rays wrongly hit or missed against the sphere's distance,
/// for each method in each layout, over the share f32 inputs cannot resolve (rays within 8 ulps
/// of the distance of the silhouette). A share of 0 is drawn at the floor, one ray in `rays`.
pub fn chart_far_sphere(
    sweeps: &[(
        &str,
        Vec<raystages_lab::probe::SweepPoint>,
        Vec<raystages_lab::probe::SweepPoint>,
    )],
    rays: usize,
    path: &std::path::Path,
    adapter: &str,
) {
    let (w, h) = (900, 600);
    let mut buffer = vec![0u8; (w * h * 3) as usize];
    let floor = 0.5 / rays as f64;
    let share = |x: f64| x.max(floor);
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (w, h)).into_drawing_area();
        root.fill(&WHITE).expect("draw");
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("Ray/sphere: rays wrongly hit or missed against distance ({adapter})"),
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d((1.0..2e6f64).log_scale(), (floor..1.0f64).log_scale())
            .expect("a chart");
        chart
            .configure_mesh()
            .x_label_formatter(&|v| format!("{v:.0e}"))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .x_desc("distance / radius (log)")
            .y_desc("share of rays wrong (log; the floor is none)")
            .label_style(("sans-serif", 14))
            .draw()
            .expect("draw");
        let lecture_colors = [RED, RGBColor(230, 120, 0), MAGENTA];
        let robust_colors = [BLUE, RGBColor(0, 150, 150), GREEN];
        for (i, (layout, lecture, robust)) in sweeps.iter().enumerate() {
            for (method, sweep, color) in [
                ("lecture", lecture, lecture_colors[i % 3]),
                ("robust", robust, robust_colors[i % 3]),
            ] {
                chart
                    .draw_series(LineSeries::new(
                        sweep.iter().map(|p| (p.distance, share(p.wrong))),
                        color.stroke_width(2),
                    ))
                    .expect("draw")
                    .label(format!("{method}, {layout}"))
                    .legend(move |(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], color));
            }
        }
        if let Some((_, lecture, _)) = sweeps.first() {
            chart
                .draw_series(DashedLineSeries::new(
                    lecture.iter().map(|p| (p.distance, share(p.unresolved))),
                    6,
                    4,
                    BLACK.stroke_width(1),
                ))
                .expect("draw")
                .label("unresolvable in f32 (within 8 ulps of D of the silhouette)")
                .legend(|(x, y)| PathElement::new(vec![(x - 10, y), (x + 10, y)], BLACK));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .expect("draw");
        root.present().expect("draw");
    }
    save(&buffer, w, h, path);
}

/// Log-scale bounds with a margin.
/// 1, 2 and 5 times every power of ten from `lo` to `hi`, so that a log axis is labelled in
/// each decade, and inside one that spans less than a decade.
fn decades(lo: f64, hi: f64) -> Vec<f64> {
    (lo.log10().floor() as i32..=hi.log10().ceil() as i32)
        .flat_map(|e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e)))
        .filter(|v| (lo..=hi).contains(v))
        .collect()
}

/// "1000", "2", "0.05": a key point as it is written, to its one significant digit.
fn decade_label(v: f64) -> String {
    let decimals = (-v.log10().floor()).max(0.0) as usize;
    format!("{v:.decimals$}")
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    (lo / 1.5, hi * 1.5)
}
