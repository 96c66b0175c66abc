//! Bad files (docs/cad.md, "Bad files"): each refused with an error naming the entity (`#id`
//! or IGES directory entry) and the reason; and the file-level cases (not STEP or IGES,
//! truncated, no surface, a face out of range). Most are the kernel's files with one thing
//! changed. Also units by SI prefix and surfaces without faces.

use glide_import::{read_cad, FaceSurface, Format, ImportError, Units};
use std::path::PathBuf;

fn data(name: &str) -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read_to_string(p).unwrap()
}

fn step(text: &str) -> Result<glide_import::CadFile, ImportError> {
    read_cad(Format::Step, text.as_bytes())
}

/// The error of importing the only B-spline face of `text`.
fn face_error(text: &str) -> String {
    match step(text).and_then(|c| c.face(None, Units::Millimetre)) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

fn changed(file: &str, from: &str, to: &str) -> String {
    let text = data(file);
    assert!(text.contains(from), "{file} has `{from}`");
    text.replacen(from, to, 1)
}

#[test]
fn a_degree_above_five_names_the_entity() {
    let e = face_error(&changed(
        "plain_mm.step",
        "WITH_KNOTS('',3,3,(",
        "WITH_KNOTS('',6,3,(",
    ));
    assert!(e.starts_with("#34 B_SPLINE_SURFACE_WITH_KNOTS"), "{e}");
    assert!(e.contains("degree is 6"), "{e}");
}

#[test]
fn decreasing_knots_name_the_entity() {
    let e = face_error(&changed(
        "plain_mm.step",
        "(0.,1.,2.5,4.)",
        "(0.,2.5,1.,4.)",
    ));
    assert!(e.starts_with("#34 ") && e.contains("knots decrease"), "{e}");
}

#[test]
fn a_weight_not_above_zero_names_the_entity_and_the_weight() {
    let e = face_error(&changed(
        "rational_mm.step",
        "SURFACE((\n    (1.,1.8,",
        "SURFACE((\n    (1.,-1.8,",
    ));
    assert!(
        e.contains("RATIONAL_B_SPLINE_SURFACE") && e.contains("weight [0][1]"),
        "{e}"
    );
    let e = face_error(&changed(
        "rational_mm.step",
        "SURFACE((\n    (1.,1.8,",
        "SURFACE((\n    (1.,0.,",
    ));
    assert!(e.contains("must be > 0"), "{e}");
}

/// A STEP file with the given DATA section.
fn file(data: &str) -> String {
    format!("ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\nFILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n{data}ENDSEC;\nEND-ISO-10303-21;\n")
}

#[test]
fn a_net_above_256_is_refused_before_its_points_are_read() {
    // 257 rows of references to a point that does not exist: refused by the size alone.
    let row = "(#9,#9)";
    let rows = vec![row; 257].join(",");
    let text = file(&format!(
        "#1=B_SPLINE_SURFACE_WITH_KNOTS('',1,1,({rows}),.UNSPECIFIED.,.F.,.F.,.F.,(2,255,2),(2,2),(0.,1.,2.),(0.,1.),.UNSPECIFIED.);\n"
    ));
    let e = face_error(&text);
    assert!(
        e.starts_with("#1 ") && e.contains("257 x 2, more than the limit of 256 x 256"),
        "{e}"
    );
}

#[test]
fn an_unsupported_surface_type_is_named() {
    let text = file("#1=ADVANCED_FACE('',(#5),#2,.T.);\n#2=SURFACE_OF_REVOLUTION('',#3,#4);\n");
    let cad = step(&text).unwrap();
    let e = cad
        .face(Some(0), Units::Millimetre)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("#2 SURFACE_OF_REVOLUTION") && e.contains("not supported"),
        "{e}"
    );
    let listing = cad.listing(Units::Millimetre);
    assert!(listing[0].contains("cannot be imported"), "{listing:?}");
}

#[test]
fn a_missing_reference_names_both_entities() {
    let text = file("#1=ADVANCED_FACE('',(#5),#7,.T.);\n");
    let e = step(&text)
        .unwrap()
        .face(Some(0), Units::Millimetre)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("#1 ADVANCED_FACE") && e.contains("#7, which is not defined"),
        "{e}"
    );
}

#[test]
fn empty_lists_are_read() {
    // ruststep's lists have at least one element; the reader gives it a `$`.
    let text = file("#1=PRODUCT('a','b','',());\n#2=ADVANCED_FACE('',( ),#3,.T.);\n#3=SURFACE_OF_REVOLUTION('',#3,#4);\n");
    let cad = step(&text).unwrap();
    assert_eq!(cad.faces.len(), 1);
}

#[test]
fn a_syntax_error_names_the_entity_and_line() {
    let text = file("#1=CARTESIAN_POINT('',(0.,0.,0.));\n#2=CARTESIAN_POINT('',(0.,0.,0.);\n#3=CARTESIAN_POINT('',(0.,0.,0.));\n");
    let e = step(&text).unwrap_err();
    assert!(
        matches!(&e, ImportError::Entity { entity, .. } if entity == "#2"),
        "{e}"
    );
    assert!(e.to_string().contains("line 9"), "{e}");
}

#[test]
fn truncated_files_say_so() {
    let text = data("plain_mm.step");
    for cut in [text.len() / 2, text.len() - 40, 200] {
        let e = step(&text[..cut]).unwrap_err();
        assert!(matches!(e, ImportError::Truncated(_)), "cut at {cut}: {e}");
    }
    let iges = data("plain_mm.igs");
    let e = read_cad(Format::Iges, &iges.as_bytes()[..iges.len() / 2]).unwrap_err();
    assert!(matches!(e, ImportError::Truncated(_)), "{e}");
}

#[test]
fn files_that_are_not_step_or_iges_are_refused() {
    let e = step("{\"mode\": \"glide\"}").unwrap_err();
    assert!(
        matches!(e, ImportError::NotFormat { format: "STEP", .. }),
        "{e}"
    );
    let e = read_cad(Format::Iges, b"hello\nworld\n").unwrap_err();
    assert!(
        matches!(e, ImportError::NotFormat { format: "IGES", .. }),
        "{e}"
    );
    assert!(Format::of("part.txt", b"nothing").is_err());
    assert_eq!(
        Format::of("part.txt", data("plain_mm.step").as_bytes()).unwrap(),
        Format::Step
    );
    assert_eq!(
        Format::of("x", data("plain_mm.igs").as_bytes()).unwrap(),
        Format::Iges
    );
}

#[test]
fn no_surface_and_a_face_out_of_range() {
    let e = step(&file("#1=CARTESIAN_POINT('',(0.,0.,0.));\n")).unwrap_err();
    assert!(matches!(e, ImportError::NoSurface(_)), "{e}");
    let cad = step(&data("plain_mm.step")).unwrap();
    let e = cad.face(Some(3), Units::Millimetre).unwrap_err();
    assert_eq!(e, ImportError::FaceOutOfRange { index: 3, count: 1 });
}

#[test]
fn several_faces_without_a_choice_list_them() {
    let cad = step(&data("cylinder_mm.step")).unwrap();
    let e = cad.face(None, Units::Millimetre).unwrap_err().to_string();
    assert!(
        e.contains("no B-spline face among 3") && e.contains("--face"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 4, "{e}");
}

#[test]
fn si_prefixes_scale_the_coordinates() {
    let control = |text: &str| match step(text)
        .unwrap()
        .face(None, Units::Millimetre)
        .unwrap()
        .surface
    {
        FaceSurface::BSpline(b) => b.control[0][0],
        _ => unreachable!(),
    };
    let mm = control(&data("plain_mm.step"));
    let cm = control(&changed(
        "plain_mm.step",
        "SI_UNIT(.MILLI.,.METRE.)",
        "SI_UNIT(.CENTI.,.METRE.)",
    ));
    let m = control(&changed(
        "plain_mm.step",
        "SI_UNIT(.MILLI.,.METRE.)",
        "SI_UNIT($,.METRE.)",
    ));
    for k in 0..3 {
        assert!((cm[k] - 10.0 * mm[k]).abs() < 1e-12 * mm[k].abs().max(1.0));
        assert!((m[k] - 1000.0 * mm[k]).abs() < 1e-12 * mm[k].abs().max(1.0));
    }
}

#[test]
fn a_file_without_faces_lists_its_surfaces() {
    let text = data("plain_mm.step").replace("ADVANCED_FACE", "ADVANCED_FACX");
    let cad = step(&text).unwrap();
    assert_eq!(cad.faces.len(), 1);
    assert_eq!(cad.faces[0].entity, "#34");
    cad.face(None, Units::Millimetre).unwrap();
    // An analytic surface has no range without its face.
    let text = data("cylinder_mm.step").replace("ADVANCED_FACE", "ADVANCED_FACX");
    let cad = step(&text).unwrap();
    let e = cad
        .face(Some(0), Units::Millimetre)
        .unwrap_err()
        .to_string();
    assert!(e.contains("without a face has no range"), "{e}");
}

#[test]
fn iges_degree_above_five_names_the_directory_entry() {
    let text = changed("plain_mm.igs", "128,5,4,3,3,", "128,5,4,7,3,");
    let cad = read_cad(Format::Iges, text.as_bytes()).unwrap();
    let e = cad.face(None, Units::Millimetre).unwrap_err().to_string();
    assert!(
        e.starts_with("directory entry 3 (type 128)") && e.contains("degree is 7"),
        "{e}"
    );
}

/// An IGES file (mm) of a bilinear patch (DE 1) whose matrix (DE 3: a quarter turn about z
/// and a shift by 10 along x) references another (DE 5: a shift by 5 along z); the patch's
/// record spans two parameter lines.
fn iges_with_matrices() -> String {
    let line = |data: &str, section: char, n: usize| format!("{data:<72}{section}{n:>7}\n");
    let mut out = line("a bilinear patch with matrices", 'S', 1);
    out += &line(
        ",,4HTest,4HFile,3HSys,3HPre,32,308,15,308,15,4HRecv,1.,2,2HMM,1,0.01,;",
        'G',
        1,
    );
    let de = |t: i64, p: usize, m: usize, count: usize, n: usize| {
        let a = format!(
            "{t:>8}{p:>8}{:>8}{:>8}{:>8}{:>8}{m:>8}{:>8}{:>8}",
            0, 0, 0, 0, 0, "00000000"
        );
        let b = format!("{t:>8}{:>8}{:>8}{count:>8}{:>8}", 0, 0, 0);
        line(&a, 'D', 2 * n - 1) + &line(&b, 'D', 2 * n)
    };
    out += &de(128, 1, 3, 2, 1);
    out += &de(124, 3, 5, 1, 2);
    out += &de(124, 4, 0, 1, 3);
    let p = |data: &str, de: usize, n: usize| format!("{data:<64} {de:>7}P{n:>7}\n");
    // K1 = K2 = 1, degree 1 x 1, polynomial; knots; weights; points (u fastest); ranges.
    out += &p(
        "128,1,1,1,1,0,0,1,0,0,0.,0.,1.,1.,0.,0.,1.,1.,1.,1.,1.,1.,",
        1,
        1,
    );
    out += &p("0.,0.,0.,1.,0.,0.,0.,1.,0.,1.,1.,1.,0.,1.,0.,1.;", 1, 2);
    out += &p("124,0.,-1.,0.,10.,1.,0.,0.,0.,0.,0.,1.,0.;", 3, 3);
    out += &p("124,1.,0.,0.,0.,0.,1.,0.,0.,0.,0.,1.,5.;", 5, 4);
    out += &line("S0000001G0000001D0000006P0000004", 'T', 1);
    out
}

#[test]
fn iges_transformation_matrices_apply_inner_then_outer() {
    let cad = read_cad(Format::Iges, iges_with_matrices().as_bytes()).unwrap();
    let FaceSurface::BSpline(b) = cad.face(None, Units::Millimetre).unwrap().surface else {
        panic!("a B-spline")
    };
    // P_10 = (1, 0, 0) -> (10, 1, 0) -> (10, 1, 5); P_01 = (0, 1, 0) -> (9, 0, 5).
    assert_eq!(b.control[1][0], [10.0, 1.0, 5.0]);
    assert_eq!(b.control[0][1], [9.0, 0.0, 5.0]);
    assert_eq!(b.control[0][0], [10.0, 0.0, 5.0]);
    assert!(b.weights.is_none());
}

#[test]
fn an_iges_record_without_its_end_names_the_directory_entry() {
    // The patch's record lost its delimiter.
    let text = iges_with_matrices().replace("0.,1.;", "0.,1.,");
    let msg = read_cad(Format::Iges, text.as_bytes())
        .unwrap()
        .face(Some(0), Units::Millimetre)
        .unwrap_err()
        .to_string();
    assert!(msg.starts_with("directory entry 1 (type 128)"), "{msg}");
    assert!(msg.contains("no record delimiter"), "{msg}");
}

/// libFuzzer's input: parameter lines with characters that are not ASCII, one of them across
/// column 64 where the parameter data ends (it panicked slicing there). Refused naming the
/// first such line and column.
#[test]
fn regression_an_iges_line_that_is_not_ascii_is_refused_naming_it() {
    let text = data("regression_non_ascii_in_a_parameter_line.igs");
    let e = read_cad(Format::Iges, text.as_bytes()).unwrap_err();
    assert!(matches!(e, ImportError::Syntax { line: 25, .. }), "{e:?}");
    assert!(e.to_string().contains("column 71"), "{e}");
    assert!(e.to_string().contains("not ASCII"), "{e}");
}
