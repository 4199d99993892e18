//! Object model: catalog parsing (kinematic part only), contact hull, edges, corners, centre.

use haul_behaviors::object_model::ObjectModel;

const DRAWER: &str = "name: drawer
description: \"Drawer unit on casters\"
expected_strategy: push
kinematic:
  pose: { xyz: [0.45, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.39, 0.60, 0.61], center: [0, 0, 0.305] }
  grasp_points:
    - { name: low,  left: [-0.1, 0.30, 0.25], right: [-0.1, -0.30, 0.25] }
    - { name: high, left: [-0.1, 0.30, 0.55], right: [-0.1, -0.30, 0.55] }
physical:
  mass_kg: 26.4
  com_offset_m: [0, 0, 0]
  floor_friction: 0.05
  casters: true
";

#[test]
fn catalog_file_gives_the_kinematic_part_only() {
    let m = ObjectModel::from_catalog_yaml(DRAWER, "drawer.yaml").expect("parses");
    assert_eq!(m.name(), "drawer");
    assert_eq!(m.pose().translation.vector.x, 0.45);
    assert_eq!(m.boxes().len(), 1);
    assert_eq!(m.grasp_points()[1].name, "high");
    // A single box: the hull is its bottom rectangle, exactly (dyadic-free sums of the given
    // decimals, so compare to 1e-12).
    let hull = m.contact_hull_m();
    assert_eq!(hull.len(), 4);
    let front = m.front_bottom_edge();
    assert!((front.start_m.x - 0.195).abs() < 1e-12 && (front.start_m.y + 0.30).abs() < 1e-12);
    assert!((front.end_m.y - 0.30).abs() < 1e-12 && front.end_m.z.abs() < 1e-12);
    let back = m.back_bottom_edge();
    assert!((back.midpoint_m().x + 0.195).abs() < 1e-12);
    let [lf, rf, lb, rb] = m.bottom_corners();
    assert!((lf.x - 0.195).abs() < 1e-12 && (lf.y - 0.30).abs() < 1e-12);
    assert!((rf.x - 0.195).abs() < 1e-12 && (rf.y + 0.30).abs() < 1e-12);
    assert!((lb.x + 0.195).abs() < 1e-12 && (lb.y - 0.30).abs() < 1e-12);
    assert!((rb.x + 0.195).abs() < 1e-12 && (rb.y + 0.30).abs() < 1e-12);
    assert!((m.shape_centre_m().z - 0.305).abs() < 1e-12);
}

#[test]
fn hull_of_two_boxes_is_their_bottom_faces_only() {
    // A table-like object: two legs on the floor and a top slab that overhangs them; the slab
    // is not on the floor, so it does not enter the hull.
    let src = "name: stool
kinematic:
  pose: { xyz: [0.5, 0.0, 0.0], rpy: [0, 0, 0.0] }
  boxes:
    - { size: [0.1, 0.1, 0.4], center: [-0.15, 0.0, 0.2] }
    - { size: [0.1, 0.1, 0.4], center: [0.15, 0.1, 0.2] }
    - { size: [0.6, 0.5, 0.05], center: [0.0, 0.0, 0.425] }
  grasp_points:
    - { name: top, left: [0, 0.25, 0.42], right: [0, -0.25, 0.42] }
";
    let m = ObjectModel::from_catalog_yaml(src, "stool.yaml").expect("parses");
    let hull = m.contact_hull_m();
    // Two 0.1 m squares at (-0.15, 0) and (0.15, 0.1): hull x in [-0.2, 0.2], y in [-0.05, 0.15].
    let xmax = hull.iter().map(|p| p.x).fold(f64::MIN, f64::max);
    let ymin = hull.iter().map(|p| p.y).fold(f64::MAX, f64::min);
    assert!((xmax - 0.2).abs() < 1e-12, "{hull:?}");
    assert!((ymin + 0.05).abs() < 1e-12, "{hull:?}");
    // The two squares' 8 corners: 2 lie inside the hull ((-0.1, 0.05) and (0.1, 0.05)), so 6.
    assert_eq!(hull.len(), 6, "{hull:?}");
    let front = m.front_bottom_edge();
    assert!((front.start_m.y - 0.05).abs() < 1e-12 && (front.end_m.y - 0.15).abs() < 1e-12);
    // Extreme vertex in (+x, -y): the front leg's right front corner (0.2, 0.05).
    let rf = m.bottom_corner(true, false);
    assert!(
        (rf.x - 0.2).abs() < 1e-12 && (rf.y - 0.05).abs() < 1e-12,
        "{rf:?}"
    );
    // Volume-weighted centre: legs 0.004 m^3 each, slab 0.015 m^3.
    let c = m.shape_centre_m();
    let z = (0.004 * 0.2 * 2.0 + 0.015 * 0.425) / 0.023;
    assert!((c.z - z).abs() < 1e-12, "{c:?}");
}

#[test]
fn bad_object_files_are_located_errors() {
    let e = ObjectModel::from_catalog_yaml(&DRAWER.replace("0.39, 0.60", "0.39, -0.60"), "d.yaml")
        .expect_err("negative size");
    assert!(
        e.to_string().contains("d.yaml") && e.message.contains("positive"),
        "{e}"
    );
    let e = ObjectModel::from_catalog_yaml(&DRAWER.replace("rpy", "rpyy"), "d.yaml")
        .expect_err("unknown field");
    assert_eq!(e.line_column.map(|l| l.0), Some(5), "{e}");
    let swapped = DRAWER.replace("left: [-0.1, 0.30, 0.25]", "left: [-0.1, -0.40, 0.25]");
    let e = ObjectModel::from_catalog_yaml(&swapped, "d.yaml").expect_err("left right of right");
    assert!(e.message.contains("low"), "{e}");
}
