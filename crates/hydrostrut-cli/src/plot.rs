//! Line plots of simulation results, as PNG or SVG by the file extension. Text uses the DejaVu
//! Sans font compiled into the binary, so plots need no system fonts.

use crate::output::PathOutput;
use anyhow::{bail, Context, Result};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

/// One curve of a plot.
pub struct Series<'a> {
    /// Legend label: the curve's condition (current, frequency, layout...).
    pub label: &'a str,
    /// Points `(x, y)`; non-finite ones break the line.
    pub points: Vec<(f64, f64)>,
    /// Drawn wide and light beneath the others (a measurement under a model).
    pub wide: bool,
}

/// Distinct line colours (Tableau 10, then darker and lighter ones), so that up to 16 curves
/// never share a colour.
const COLORS: [RGBColor; 16] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(0, 0, 0),
    RGBColor(0, 90, 50),
    RGBColor(120, 0, 90),
    RGBColor(255, 187, 120),
    RGBColor(110, 110, 0),
    RGBColor(0, 60, 140),
];

/// Plot size, pixels.
const SIZE: (u32, u32) = (1000, 650);

fn bounds(series: &[Series]) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(a, b) in &s.points {
            if a.is_finite() && b.is_finite() {
                x = (x.0.min(a), x.1.max(a));
                y = (y.0.min(b), y.1.max(b));
            }
        }
    }
    let pad = |(lo, hi): (f64, f64)| {
        if !lo.is_finite() {
            return (0.0, 1.0);
        }
        let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
        (lo - 0.05 * span, hi + 0.05 * span)
    };
    (pad(x), pad(y))
}

/// The runs of finite points of a curve, each at most four points per pixel column of a plot
/// `columns` wide when x only increases (a time axis): the first, lowest, highest and last
/// point of every column, in their order, so the envelope of dense or noisy data is kept and
/// no line is drawn between points that were not neighbours. Curves whose x goes back and
/// forth (force against displacement) are kept whole.
pub fn runs(points: &[(f64, f64)], x_range: (f64, f64), columns: usize) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for run in points
        .split(|(x, y)| !(x.is_finite() && y.is_finite()))
        .filter(|r| !r.is_empty())
    {
        let increasing = run.windows(2).all(|w| w[1].0 >= w[0].0);
        if !increasing || run.len() <= 4 * columns {
            out.push(run.to_vec());
            continue;
        }
        let width = (x_range.1 - x_range.0) / columns as f64;
        let column = |x: f64| ((x - x_range.0) / width).floor() as i64;
        let mut kept = Vec::with_capacity(4 * columns);
        let mut k = 0;
        while k < run.len() {
            let c = column(run[k].0);
            let mut end = k;
            let (mut lo, mut hi) = (k, k);
            while end < run.len() && column(run[end].0) == c {
                if run[end].1 < run[lo].1 {
                    lo = end;
                }
                if run[end].1 > run[hi].1 {
                    hi = end;
                }
                end += 1;
            }
            let mut picks = [k, lo.min(hi), lo.max(hi), end - 1];
            picks.sort_unstable();
            let mut last = usize::MAX;
            for p in picks {
                if p != last {
                    kept.push(run[p]);
                    last = p;
                }
            }
            k = end;
        }
        out.push(kept);
    }
    out
}

/// The points of a run at least `min_px` pixels apart (`px` pixels per unit along x and y),
/// the first and the last kept: lines of sub-pixel segments are drawn with gaps, and no more
/// detail can show.
pub fn thinned(run: &[(f64, f64)], px: (f64, f64), min_px: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(run.len().min(8192));
    for (k, &p) in run.iter().enumerate() {
        let far = out.last().is_none_or(|q| {
            let (dx, dy) = ((p.0 - q.0) * px.0, (p.1 - q.1) * px.1);
            dx * dx + dy * dy >= min_px * min_px
        });
        if far || k + 1 == run.len() {
            out.push(p);
        }
    }
    out
}

/// A tick label without needless digits (`-5000`, `0.25`, `1.35e7`) on an axis spanning
/// `span`: a tick within `1e-9 span` of zero is `0` (not `-1.11e-16`).
fn tick(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span {
        return "0".into();
    }
    if v.abs() >= 1e6 || v.abs() < 1e-3 {
        let s = format!("{v:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = m.trim_end_matches('0').trim_end_matches('.');
        return format!("{m}e{e}");
    }
    let s = format!("{v:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_x: bool,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: &dyn std::fmt::Debug| anyhow::anyhow!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let labelled = series.len() > 1 || series.iter().any(|s| !s.label.is_empty());
    // the legend has its own column right of the chart: it never covers a curve
    let longest = series
        .iter()
        .map(|s| s.label.chars().count())
        .max()
        .unwrap_or(0);
    let legend_width = if labelled {
        (longest as u32 * 8 + 60).clamp(120, 360)
    } else {
        0
    };
    let (plot_area, legend_area) = root.split_horizontally(SIZE.0 - legend_width);
    let ((x0, x1), (y0, y1)) = bounds(series);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .x_label_formatter(&|v| {
            if log_x {
                // the axis holds log10 x: label the value, to three significant digits
                let x = 10f64.powf(*v);
                let digits = (2 - x.log10().floor() as i32).max(0) as usize;
                let s = format!("{x:.digits$}");
                if s.contains('.') {
                    s.trim_end_matches('0').trim_end_matches('.').to_string()
                } else {
                    s
                }
            } else {
                tick(*v, x1 - x0)
            }
        })
        .y_label_formatter(&|v| tick(*v, y1 - y0))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| err(&e))?;
    let (w_px, h_px) = chart.plotting_area().dim_in_pixel();
    let columns = w_px.max(1) as usize;
    let px = (w_px as f64 / (x1 - x0), h_px as f64 / (y1 - y0));
    let style = |k: usize, s: &Series| {
        let color = COLORS[k % COLORS.len()];
        if s.wide {
            color.mix(0.45).stroke_width(5)
        } else {
            color.stroke_width(2)
        }
    };
    // wide curves first, beneath
    let mut order: Vec<usize> = (0..series.len()).collect();
    order.sort_by_key(|k| !series[*k].wide);
    for k in order {
        let s = &series[k];
        let st = style(k, s);
        for run in runs(&s.points, (x0, x1), columns) {
            // segment by segment: a wide polyline's mitred joins shoot spikes out of the axes
            // where noisy data turns back
            let run = thinned(&run, px, 1.5);
            if run.len() == 1 {
                chart
                    .draw_series(std::iter::once(Circle::new(run[0], 3, st.filled())))
                    .map_err(|e| err(&e))?;
            }
            chart
                .draw_series(
                    run.windows(2)
                        .map(|w| PathElement::new(vec![w[0], w[1]], st)),
                )
                .map_err(|e| err(&e))?;
        }
    }
    if labelled {
        let line_height = 22;
        let top = 60;
        for (k, s) in series.iter().enumerate() {
            let y = top + line_height * k as i32;
            let color = COLORS[k % COLORS.len()];
            let st = if s.wide {
                color.mix(0.45).stroke_width(5)
            } else {
                color.stroke_width(3)
            };
            legend_area
                .draw(&PathElement::new(vec![(6, y), (36, y)], st))
                .map_err(|e| err(&e))?;
            legend_area
                .draw(&Text::new(
                    s.label.to_string(),
                    (44, y - 8),
                    ("sans-serif", 14).into_font(),
                ))
                .map_err(|e| err(&e))?;
        }
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Draws `series` into `path` (`.png` or `.svg`): drawn into a temporary file beside it, then
/// renamed into place, so a failed plot leaves no half-written file.
pub fn line_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<()> {
    plot_file(path, title, x_label, y_label, series, false)
}

/// As [`line_plot`], with a logarithmic x axis (frequencies): x must be positive.
pub fn line_plot_log_x(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<()> {
    let logged: Vec<Series> = series
        .iter()
        .map(|s| Series {
            label: s.label,
            points: s
                .points
                .iter()
                .map(|&(x, y)| (if x > 0.0 { x.log10() } else { f64::NAN }, y))
                .collect(),
            wide: s.wide,
        })
        .collect();
    plot_file(path, title, x_label, y_label, &logged, true)
}

fn plot_file(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_x: bool,
) -> Result<()> {
    register_font();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let out = PathOutput::create(path)?;
    let temp = out.path().to_path_buf();
    let size = SIZE;
    let result = match ext.as_deref() {
        Some("svg") => draw(
            SVGBackend::new(&temp, size).into_drawing_area(),
            title,
            x_label,
            y_label,
            series,
            log_x,
        ),
        Some("png") => draw(
            BitMapBackend::new(&temp, size).into_drawing_area(),
            title,
            x_label,
            y_label,
            series,
            log_x,
        ),
        _ => bail!("{}: plot files must end in .png or .svg", path.display()),
    };
    result.with_context(|| format!("{}: cannot draw the plot", path.display()))?;
    out.commit()
}

#[cfg(test)]
mod tests {
    use super::{runs, thinned, tick};

    #[test]
    fn dense_time_curves_keep_their_envelope_in_a_few_points_per_column() {
        // 100 000 points of a noisy signal over 500 columns
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|k| {
                let t = k as f64 * 1e-4;
                (
                    t,
                    (t * 3.0).sin() + 0.1 * ((k * 7919 % 1000) as f64 / 500.0 - 1.0),
                )
            })
            .collect();
        let r = runs(&pts, (0.0, 10.0), 500);
        assert_eq!(r.len(), 1);
        assert!(r[0].len() <= 4 * 500 + 4, "{}", r[0].len());
        let max = |p: &[(f64, f64)]| p.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let min = |p: &[(f64, f64)]| p.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert_eq!(max(&r[0]), max(&pts));
        assert_eq!(min(&r[0]), min(&pts));
        assert!(r[0].windows(2).all(|w| w[1].0 >= w[0].0));
        // a non-finite point breaks the line; a loop (x back and forth) is kept whole
        let broken = [(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0), (3.0, 4.0)];
        assert_eq!(runs(&broken, (0.0, 3.0), 500).len(), 2);
        let lp: Vec<(f64, f64)> = (0..5000)
            .map(|k| ((k as f64 * 0.01).sin(), k as f64))
            .collect();
        assert_eq!(runs(&lp, (-1.0, 1.0), 100)[0].len(), 5000);
    }

    #[test]
    fn ticks_have_no_needless_digits() {
        assert_eq!(tick(-5000.0, 1e4), "-5000");
        assert_eq!(tick(0.25, 1.0), "0.25");
        assert_eq!(tick(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick(1.35e7, 1e7), "1.35e7");
        assert_eq!(tick(-1.1102230246251565e-16, 1.0), "0");
        assert_eq!(tick(-2e-5, 1e-4), "-2e-5");
    }

    #[test]
    fn thinning_keeps_points_a_pixel_and_a_half_apart_and_both_ends() {
        let run: Vec<(f64, f64)> = (0..=1000).map(|k| (k as f64 * 0.001, 0.0)).collect();
        // 100 px per unit: 0.1 px between points, 1.5 px kept
        let t = thinned(&run, (100.0, 100.0), 1.5);
        assert_eq!(t.first(), run.first());
        assert_eq!(t.last(), run.last());
        assert!(t
            .windows(2)
            .rev()
            .skip(1)
            .all(|w| (w[1].0 - w[0].0) * 100.0 >= 1.5 - 1e-9));
        assert!(t.len() <= 68 && t.len() >= 66, "{}", t.len());
    }
}
