//! `fuzzynav figure` (spec §15): the SVG is the renderer's, byte for byte;
//! the PNG is a real image at twice the size; every bad flag is one line
//! naming it.

mod common;
use common::{fuzzynav, input_error, temp_dir};
use fuzzynav_draw::figure::{figure_svg, FigureKind, FigureOptions};

#[test]
fn the_svg_is_the_renderers_figure() {
    let dir = temp_dir("figure-svg");
    let out = dir.join("fig.svg");
    let o = fuzzynav(&[
        "figure",
        "paper-dynamic",
        "--kind",
        "omega",
        "--width",
        "640",
        "--height",
        "240",
        "--t",
        "30",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let got = std::fs::read_to_string(&out).unwrap();
    let s = fuzzynav::scenario::preset("paper-dynamic").unwrap();
    let want = figure_svg(
        &s,
        FigureKind::parse("omega").unwrap(),
        &FigureOptions {
            width: 640,
            height: 240,
            t: Some(30.0),
        },
    )
    .unwrap();
    assert_eq!(got, want);
    assert!(got.contains("paper-dynamic · ω(t)"));
    // `--out -` writes the same SVG to stdout.
    let o = fuzzynav(&[
        "figure",
        "paper-dynamic",
        "--kind",
        "omega",
        "--width",
        "640",
        "--height",
        "240",
        "--t",
        "30",
        "--out",
        "-",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(String::from_utf8(o.stdout).unwrap(), want);
}

#[test]
fn the_png_is_twice_the_size() {
    let dir = temp_dir("figure-png");
    let out = dir.join("fig.png");
    let o = fuzzynav(&[
        "figure",
        "paper-static",
        "--kind",
        "scene",
        "--width",
        "300",
        "--height",
        "200",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let png = std::fs::read(&out).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // IHDR: width and height, big-endian, at bytes 16..24.
    let w = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert_eq!((w, h), (600, 400));
    // --format png writes a PNG whatever the name.
    let out2 = dir.join("fig.img");
    let o = fuzzynav(&[
        "figure",
        "paper-static",
        "--kind",
        "x",
        "--format",
        "png",
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(&std::fs::read(&out2).unwrap()[..4], b"\x89PNG");
}

#[test]
fn every_bad_flag_is_one_line_naming_it() {
    let dir = temp_dir("figure-bad");
    let svg = dir.join("a.svg");
    let svg = svg.to_str().unwrap();
    for (args, flag) in [
        (
            vec!["--kind", "bogus", "--out", svg],
            "--kind must be one of scene, omega, x, y, e",
        ),
        (
            vec!["--kind", "scene", "--width", "abc", "--out", svg],
            "--width must be",
        ),
        (
            vec!["--kind", "scene", "--width", "5", "--out", svg],
            "--width must be",
        ),
        (
            vec!["--kind", "scene", "--height", "100000", "--out", svg],
            "--height must be",
        ),
        (
            vec!["--kind", "scene", "--t", "-1", "--out", svg],
            "--t must be",
        ),
        (
            vec!["--kind", "scene", "--t", "1e9", "--out", svg],
            "--t must be",
        ),
        (
            vec!["--kind", "scene", "--t", "soon", "--out", svg],
            "--t must be",
        ),
        (
            vec!["--kind", "scene", "--out", "fig.gif"],
            "--out must end in .svg or .png",
        ),
        (
            vec!["--kind", "scene", "--format", "jpg", "--out", svg],
            "--format must be svg or png",
        ),
        (
            vec!["--kind", "scene", "--format", "png", "--out", svg],
            "--format png disagrees with --out",
        ),
    ] {
        let mut a = vec!["figure", "paper-static"];
        a.extend(args.iter().copied());
        let err = input_error(&a);
        assert!(err.contains(flag), "{a:?}: {err}");
    }
    let err = input_error(&["figure", "no-such-thing", "--kind", "scene", "--out", svg]);
    assert!(
        err.contains("no-such-thing: no such file, nor a preset name"),
        "{err}"
    );
    assert!(
        !std::path::Path::new(svg).exists(),
        "nothing is written on bad input"
    );
}
