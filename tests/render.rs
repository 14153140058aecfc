//! `phong-lab render` end to end: each test runs the real binary (one render app per process,
//! as lavapipe requires) and checks the PNG against the CPU formula.

mod common;

use std::{path::PathBuf, process::Command};

use bevy::math::Vec3;
use common::{compare, probe_reference};
use phong_lab::{
    lighting::{
        Attenuation, LightKind, LightingOptions, SpecularModel, SurfaceCoefficients, to_8bit,
    },
    material::PhongLight,
    scenes::probe::ProbeSettings,
};

const SIZE: u32 = 160;

fn out_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("render-tests");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(format!("{name}.png"))
}

fn csv(v: Vec3) -> String {
    format!("{},{},{}", v.x, v.y, v.z)
}

/// The command-line arguments that set the probe up as `settings` says.
fn probe_args(settings: &ProbeSettings) -> Vec<String> {
    let s = &settings.surface;
    let light = &settings.light;
    let mut args = vec![
        format!("--camera={}", csv(settings.camera_position)),
        format!("--fov={}", settings.fov_degrees),
        format!("--light-pos={}", csv(settings.light_position)),
        format!("--light-color={}", csv(light.color)),
        format!("--light-intensity={}", light.intensity),
        format!("--object-color={}", csv(s.color)),
        format!("--ka={}", s.ka),
        format!("--kd={}", s.kd),
        format!("--ks={}", s.ks),
        format!("--shininess={}", s.shininess),
    ];
    if !light.on {
        args.push("--light-off".into());
    }
    match light.attenuation {
        Attenuation::None => args.push("--attenuation=none".into()),
        Attenuation::InverseDistance => args.push("--attenuation=inverse-distance".into()),
        Attenuation::Quadratic {
            constant,
            linear,
            quadratic,
        } => {
            args.push("--attenuation=quadratic".into());
            args.push(format!("--quadratic={constant},{linear},{quadratic}"));
        }
    }
    match light.kind {
        LightKind::Point => {}
        LightKind::Directional { direction } => {
            args.push("--light-kind=directional".into());
            args.push(format!("--light-dir={}", csv(direction)));
        }
        LightKind::Spot {
            direction,
            inner_deg,
            outer_deg,
        } => {
            args.push("--light-kind=spot".into());
            args.push(format!("--light-dir={}", csv(direction)));
            args.push(format!("--spot={inner_deg},{outer_deg}"));
        }
    }
    args
}

fn render(name: &str, extra: &[String], width: u32, height: u32) -> image::RgbImage {
    render_scene("probe", name, extra, width, height)
}

fn render_scene(
    scene: &str,
    name: &str,
    extra: &[String],
    width: u32,
    height: u32,
) -> image::RgbImage {
    let out = out_path(name);
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args(["render", "--scene", scene])
        .args([
            "--width",
            &width.to_string(),
            "--height",
            &height.to_string(),
        ])
        .arg("--out")
        .arg(&out)
        .args(extra)
        .output()
        .expect("the phong-lab binary runs");
    assert!(
        output.status.success(),
        "render {name} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    image::open(&out).expect("the PNG opens").into_rgb8()
}

/// Renders the probe and holds it to the issue's bar: on the pixels with N·V > 0.3, 99.5%
/// within 2/255 of the ray-cast reference in every channel and none beyond 16/255.
fn assert_probe_matches(name: &str, settings: ProbeSettings) {
    assert_probe_matches_with(name, settings, &LightingOptions::default(), &[]);
}

fn assert_probe_matches_with(
    name: &str,
    settings: ProbeSettings,
    options: &LightingOptions,
    extra: &[&str],
) {
    let mut args = probe_args(&settings);
    args.extend(extra.iter().map(|a| a.to_string()));
    let rendered = render(name, &args, SIZE, SIZE);
    let reference = common::probe_reference_with(options, &settings, SIZE, SIZE);
    assert_meets_the_parity_bar(name, &reference, &rendered);
}

/// The parity bar: on the sphere's pixels with N·V > 0.3 (more than 1,000 of them), 99.5 %
/// within 2/255 of the reference in every channel and none beyond 16/255.
fn assert_meets_the_parity_bar(
    name: &str,
    reference: &common::Reference,
    rendered: &image::RgbImage,
) {
    let result = compare(reference, rendered, 0.3, 2);
    assert!(
        result.compared > 1000,
        "{name}: too few sphere pixels: {result:?}"
    );
    assert!(
        result.fraction_within() >= 0.995 && result.max_difference <= 16,
        "{name}: {:.4} within 2/255, max difference {} at {:?} (image {})",
        result.fraction_within(),
        result.max_difference,
        result.worst_pixel,
        out_path(name).display()
    );
}

fn light(color: Vec3, intensity: f32, attenuation: Attenuation) -> PhongLight {
    PhongLight {
        color,
        intensity,
        attenuation,
        ..PhongLight::default()
    }
}

fn with_kind(light_position: Vec3, kind: LightKind) -> ProbeSettings {
    ProbeSettings {
        light_position,
        light: PhongLight {
            kind,
            ..ProbeSettings::default().light
        },
        ..ProbeSettings::default()
    }
}

#[test]
fn parity_directional_light() {
    // From the upper right, front: a terminator across the sphere and a highlight off-centre.
    let kind = LightKind::Directional {
        direction: Vec3::new(-1.0, -0.6, -0.8),
    };
    // The position is where the light entity stands; a directional light ignores it.
    assert_probe_matches("directional", with_kind(Vec3::new(0.0, -30.0, 2.0), kind));
    assert_probe_matches_with(
        "directional-blinn",
        with_kind(Vec3::new(0.0, 0.0, 5.0), kind),
        &LightingOptions {
            specular_model: SpecularModel::BlinnPhong,
            ..LightingOptions::default()
        },
        &["--specular=blinn-phong"],
    );
}

#[test]
fn parity_spot_with_a_soft_edge_crossing_the_sphere() {
    let kind = LightKind::Spot {
        direction: Vec3::new(0.1, 0.05, -1.0),
        inner_deg: 8.0,
        outer_deg: 14.0,
    };
    assert_probe_matches("spot-soft", with_kind(Vec3::new(0.0, 0.0, 3.0), kind));
}

#[test]
fn parity_spot_with_a_hard_edge() {
    let kind = LightKind::Spot {
        direction: Vec3::new(-0.3, 0.1, -1.0),
        inner_deg: 15.0,
        outer_deg: 15.0,
    };
    let settings = with_kind(Vec3::new(1.0, 0.0, 3.0), kind);
    assert_probe_matches("spot-hard", settings.clone());
    // The edge crosses the sphere: some of its pixels are lit and some are not.
    let reference = common::probe_reference(&settings, SIZE, SIZE);
    let ambient_only = to_8bit(settings.surface.color * settings.surface.ka);
    let (lit, dark) = reference
        .pixels
        .iter()
        .flatten()
        .fold((0, 0), |(lit, dark), (pixel, _)| {
            if *pixel == ambient_only {
                (lit, dark + 1)
            } else {
                (lit + 1, dark)
            }
        });
    assert!(lit > 500 && dark > 500, "lit {lit}, dark {dark}");
}

#[test]
fn parity_lecture_defaults() {
    assert_probe_matches("defaults", ProbeSettings::default());
}

#[test]
fn parity_no_attenuation() {
    assert_probe_matches(
        "attenuation-none",
        ProbeSettings {
            light: light(Vec3::ONE, 1.0, Attenuation::None),
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_quadratic_attenuation() {
    assert_probe_matches(
        "attenuation-quadratic",
        ProbeSettings {
            light_position: Vec3::new(2.0, 1.0, 3.0),
            light: light(Vec3::ONE, 2.0, Attenuation::DEFAULT_QUADRATIC),
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_light_off_is_ambient_only() {
    let settings = ProbeSettings {
        light_position: Vec3::new(2.0, 2.0, 2.0),
        light: PhongLight {
            on: false,
            ..light(Vec3::new(1.0, 1.0, 0.0), 4.0, Attenuation::InverseDistance)
        },
        ..ProbeSettings::default()
    };
    assert_probe_matches("light-off", settings.clone());
    // Ambient only: Ka·Ia·C = 0.3 · (1,1,0) · (1,0.5,0.3) everywhere on the sphere.
    let rendered = render("light-off", &probe_args(&settings), SIZE, SIZE);
    let expected = to_8bit(0.3 * Vec3::new(1.0, 1.0, 0.0) * Vec3::new(1.0, 0.5, 0.3));
    for (x, y) in [(SIZE / 2, SIZE / 2), (SIZE / 2 + 20, SIZE / 2 - 15)] {
        let got = rendered.get_pixel(x, y).0;
        for c in 0..3 {
            assert!(got[c].abs_diff(expected[c]) <= 1, "{got:?} vs {expected:?}");
        }
    }
}

#[test]
fn parity_coloured_light() {
    assert_probe_matches(
        "coloured-light",
        ProbeSettings {
            light_position: Vec3::new(-2.0, 1.5, 3.0),
            light: light(Vec3::new(1.0, 0.0, 1.0), 3.0, Attenuation::InverseDistance),
            surface: SurfaceCoefficients {
                color: Vec3::new(0.6, 0.9, 1.0),
                ..SurfaceCoefficients::default()
            },
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_low_shininess() {
    assert_probe_matches(
        "shininess-2",
        ProbeSettings {
            light_position: Vec3::new(1.5, 1.5, 3.0),
            light: light(Vec3::ONE, 2.0, Attenuation::InverseDistance),
            surface: SurfaceCoefficients {
                shininess: 2.0,
                ks: 0.5,
                ..SurfaceCoefficients::default()
            },
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_high_shininess() {
    assert_probe_matches(
        "shininess-512",
        ProbeSettings {
            light_position: Vec3::new(1.0, 2.0, 4.0),
            light: light(Vec3::ONE, 4.0, Attenuation::InverseDistance),
            surface: SurfaceCoefficients {
                shininess: 512.0,
                ..SurfaceCoefficients::default()
            },
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_zero_shininess() {
    assert_probe_matches(
        "shininess-0",
        ProbeSettings {
            light: light(Vec3::ONE, 1.0, Attenuation::InverseDistance),
            surface: SurfaceCoefficients {
                shininess: 0.0,
                ks: 0.2,
                ..SurfaceCoefficients::default()
            },
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_light_beside() {
    assert_probe_matches(
        "light-beside",
        ProbeSettings {
            light_position: Vec3::new(4.0, 0.0, 0.0),
            light: light(Vec3::ONE, 4.0, Attenuation::InverseDistance),
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_light_behind() {
    assert_probe_matches(
        "light-behind",
        ProbeSettings {
            light_position: Vec3::new(0.5, 0.5, -4.0),
            light: light(Vec3::new(0.0, 1.0, 1.0), 4.0, Attenuation::InverseDistance),
            ..ProbeSettings::default()
        },
    );
}

#[test]
fn parity_other_camera_and_fov() {
    assert_probe_matches(
        "camera-above",
        ProbeSettings {
            camera_position: Vec3::new(2.0, 3.0, 3.0),
            fov_degrees: 30.0,
            light_position: Vec3::new(-1.0, 3.0, 2.0),
            light: light(Vec3::new(1.0, 1.0, 0.0), 3.0, Attenuation::InverseDistance),
            ..ProbeSettings::default()
        },
    );
}

/// The light on the sphere's surface: by the formula every point of a perfect sphere then has
/// N·L ≤ 0 (ambient only), with d → 0 at the light. A NaN would show as black (or garbage) and
/// a division by zero as white; neither may appear. The one allowance is the tessellation: the
/// facets lie just inside the sphere, so right next to the light they see it at N·L > 0 and
/// d ≈ 0, and are lit where the perfect sphere is not.
#[test]
fn light_touching_the_surface_has_no_nan_or_infinity() {
    let settings = ProbeSettings {
        light_position: Vec3::new(0.0, 0.6, 0.8),
        light: light(Vec3::ONE, 0.2, Attenuation::InverseDistance),
        ..ProbeSettings::default()
    };
    let rendered = render("light-touching", &probe_args(&settings), SIZE, SIZE);
    let reference = probe_reference(&settings, SIZE, SIZE);
    let (lx, ly) = common::project(&settings, SIZE, SIZE, settings.light_position);
    let mut compared = 0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some((expected, n_dot_v)) = reference.pixels[(y * SIZE + x) as usize] else {
                continue;
            };
            if n_dot_v <= 0.3 {
                continue;
            }
            compared += 1;
            let got = rendered.get_pixel(x, y).0;
            let near_light = x.abs_diff(lx) <= 3 && y.abs_diff(ly) <= 3;
            for c in 0..3 {
                assert!(
                    got[c].saturating_add(2) >= expected[c],
                    "({x},{y}) darker than the formula: {got:?} vs {expected:?}"
                );
                assert!(
                    near_light || got[c] <= expected[c].saturating_add(2),
                    "({x},{y}) brighter than the formula away from the light: {got:?} vs {expected:?}"
                );
            }
        }
    }
    assert!(compared > 1000);
}

#[test]
fn colour_mixing_reaches_the_screen_unchanged() {
    // Light at (0,0,2): at the sphere's front N·L = 1; no attenuation, no ambient, no specular.
    // An odd size puts the centre pixel's centre exactly on the axis, where N·L is exactly 1.
    let full_diffuse = |light: &str, object: &str, name: &str| {
        let args: Vec<String> = [
            "--light-pos=0,0,2",
            "--attenuation=none",
            "--ka=0",
            "--ks=0",
            &format!("--light-color={light}"),
            &format!("--object-color={object}"),
        ]
        .map(String::from)
        .to_vec();
        render(name, &args, 65, 65).get_pixel(32, 32).0
    };
    assert_eq!(full_diffuse("1,1,1", "1,0,0", "white-on-red"), [255, 0, 0]);
    assert_eq!(
        full_diffuse("1,1,0", "0,1,1", "yellow-on-cyan"),
        [0, 255, 0]
    );
    // A mid value shows as round(255·v) = 102, not its gamma-encoded twin (170).
    assert_eq!(
        full_diffuse("1,1,1", "0.4,0.4,0.4", "mid-grey"),
        [102, 102, 102]
    );
}

#[test]
fn the_background_is_black_and_the_image_has_the_requested_size() {
    let image = render("size", &[], 90, 50);
    assert_eq!(image.dimensions(), (90, 50));
    assert_eq!(image.get_pixel(0, 0).0, [0, 0, 0]);
}

#[test]
fn bad_arguments_get_one_line_and_exit_status_2() {
    for (args, name) in [
        (
            vec!["--width", "abc", "--height", "8", "--out", "x.png"],
            "--width",
        ),
        (
            vec![
                "--width", "8", "--height", "8", "--out", "x.png", "--fov", "0",
            ],
            "--fov",
        ),
        (
            vec![
                "--width",
                "8",
                "--height",
                "8",
                "--out",
                "x.png",
                "--light-color",
                "1,1",
            ],
            "--light-color",
        ),
        (
            vec![
                "--width",
                "8",
                "--height",
                "8",
                "--out",
                "/no/such/dir/x.png",
            ],
            "--out",
        ),
        (
            vec![
                "--width", "8", "--height", "8", "--out", "x.png", "--camera", "0,0,0",
            ],
            "--camera",
        ),
        (
            vec!["--width", "8", "--height", "8", "--out", "x.png", "--bogus"],
            "--bogus",
        ),
    ]
    .into_iter()
    .chain(
        [
            (
                vec!["--light-kind", "directional", "--light-dir", "0,0,0"],
                "--light-dir",
            ),
            (vec!["--light-kind", "spot", "--spot", "30,20"], "--spot"),
            (vec!["--light-kind", "spot", "--spot", "10,95"], "--spot"),
            (vec!["--light-kind", "spot", "--spot", "-5,10"], "--spot"),
            (vec!["--light-kind", "sun"], "--light-kind"),
            (vec!["--spot", "10,20"], "--spot"),
            (vec!["--light-dir", "0,-1,0"], "--light-dir"),
        ]
        .map(|(light, name)| {
            let mut args = vec!["--width", "8", "--height", "8", "--out", "x.png"];
            args.extend(light);
            (args, name)
        }),
    ) {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .arg("render")
            .args(&args)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(name), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}

/// Renders the solar scene after a key script; returns the image and the `--state` JSON.
fn render_solar(name: &str, keys: &str) -> (image::RgbImage, serde_json::Value) {
    let state = out_path(name).with_extension("json");
    let args = [
        format!("--keys={keys}"),
        format!("--state={}", state.display()),
    ];
    let image = render_scene("solar", name, &args, 320, 200);
    let json = std::fs::read_to_string(&state).expect("the state file is written");
    (
        image,
        serde_json::from_str(&json).expect("the state is JSON"),
    )
}

fn json_vec3(value: &serde_json::Value) -> Vec3 {
    let a = value.as_array().expect("[x, y, z]");
    Vec3::new(
        a[0].as_f64().unwrap() as f32,
        a[1].as_f64().unwrap() as f32,
        a[2].as_f64().unwrap() as f32,
    )
}

fn solar_camera(state: &serde_json::Value) -> bevy::transform::components::Transform {
    let position = json_vec3(&state["camera"]["position"]);
    let forward = json_vec3(&state["camera"]["forward"]);
    bevy::transform::components::Transform::from_translation(position).looking_to(forward, Vec3::Y)
}

fn body_position(state: &serde_json::Value, name: &str) -> Vec3 {
    let bodies = state["bodies"].as_array().unwrap();
    let body = bodies.iter().find(|b| b["name"] == name).unwrap();
    json_vec3(&body["position"])
}

#[test]
fn solar_marker_carries_the_light_colour_after_c() {
    let (image, state) = render_solar("solar-c", "c");
    assert_eq!(state["scene"], "solar");
    assert_eq!(
        json_vec3(&state["light"]["color"]),
        Vec3::new(1.0, 1.0, 0.0)
    );
    let light = json_vec3(&state["light"]["position"]);
    let (x, y) = common::project_with(&solar_camera(&state), 45.0, 320, 200, light);
    for (dx, dy) in [(0, 0), (1, 0), (0, 1)] {
        assert_eq!(
            image.get_pixel(x + dx, y + dy).0,
            [255, 255, 0],
            "marker at ({x},{y})"
        );
    }
}

/// Which side of the sun is brighter: the one towards the light or the one away from it, at
/// points of the visible hemisphere left and right of the centre as the camera sees them.
fn sun_sides(image: &image::RgbImage, state: &serde_json::Value) -> (f32, f32) {
    let camera = solar_camera(state);
    let sun = body_position(state, "sun");
    let light = json_vec3(&state["light"]["position"]);
    let to_camera = (camera.translation - sun).normalize();
    let to_light = light - sun;
    let sideways = (to_light - to_light.dot(to_camera) * to_camera).normalize();
    let brightness = |side: f32| {
        let normal = (0.75 * side * sideways + 0.66 * to_camera).normalize();
        let point = sun + phong_lab::scenes::solar::SUN_RADIUS * normal;
        let (x, y) = common::project_with(&camera, 45.0, 320, 200, point);
        let p = image.get_pixel(x, y).0;
        p.iter().map(|&c| c as f32).sum::<f32>()
    };
    (brightness(1.0), brightness(-1.0))
}

#[test]
fn solar_lit_side_of_the_sun_faces_the_light_after_r() {
    for keys in ["r wait=90 s", "R wait=90 s"] {
        let (image, state) = render_solar(&format!("solar-{}", &keys[..1]), keys);
        let light = json_vec3(&state["light"]["position"]);
        let start = phong_lab::scenes::solar::LIGHT_START;
        assert!(
            (light - start).length() > 3.0,
            "{keys}: the light moved round: {light}"
        );
        let (towards, away) = sun_sides(&image, &state);
        assert!(
            towards > away + 60.0,
            "{keys}: towards the light {towards}, away {away}"
        );
    }
}

/// The crane's floor (the plane y = 0) and the lower body's front face (z = depth/2), pixel by
/// pixel against the CPU formula; with the light off the floor is the ambient term alone.
#[test]
fn crane_floor_and_body_face_match_the_formula_with_the_light_on_and_off() {
    use phong_lab::{lighting::shade, scenes::crane};
    const W: u32 = 320;
    const H: u32 = 200;
    // What labs.md §7 says the key leaves: `c` the next colour (white → yellow) with the light
    // on, `m` the light off; neither moves it from its start at the top right.
    // And §9's headlamp: `h` on with the main light off, the middle body turned by `n`; the
    // headlamp as the formula takes it is §9's spot where `--state` says the body put it.
    let yellow = Vec3::new(1.0, 1.0, 0.0);
    for (name, keys, color, on) in [
        ("crane-light-on", "c", yellow, true),
        ("crane-light-off", "m", Vec3::ONE, false),
        ("crane-headlamp", "m h n wait=30 n", Vec3::ONE, false),
    ] {
        let state_path = out_path(name).with_extension("json");
        let args = [
            format!("--keys={keys}"),
            format!("--state={}", state_path.display()),
        ];
        let image = render_scene("crane", name, &args, W, H);
        let state: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&state_path).unwrap()).unwrap();
        let camera = solar_camera(&state);
        assert_eq!(state["light"]["on"].as_bool(), Some(on), "{name}: {state}");
        assert_eq!(json_vec3(&state["light"]["color"]), color, "{name}");
        let light = PhongLight {
            color,
            intensity: crane::LIGHT_INTENSITY,
            on,
            ..PhongLight::default()
        }
        .sample(crane::LIGHT_START);
        let mut lights = vec![light];
        if state["headlamp"]["on"] == true {
            let (inner_deg, outer_deg) = crane::HEADLAMP_CONE_DEG;
            let headlamp = PhongLight {
                intensity: crane::HEADLAMP_INTENSITY,
                ambient: Some(Vec3::ZERO),
                kind: LightKind::Spot {
                    direction: json_vec3(&state["headlamp"]["direction"]),
                    inner_deg,
                    outer_deg,
                },
                ..PhongLight::default()
            };
            lights.push(headlamp.sample(json_vec3(&state["headlamp"]["position"])));
        }
        let headlamp_on = lights.len() == 2;
        let mut lit_by_headlamp = 0;
        let lower = json_vec3(&state["crane"]["lower_body"]);
        let half = crane::LOWER_BODY_SIZE / 2.0;
        let top = crane::LOWER_BODY_SIZE.y + crane::MIDDLE_BODY_SIZE.y + crane::ARM_SIZE.y;
        let crane_min = Vec3::new(lower.x - half.x, 0.0, -half.z) - 0.15;
        let crane_max = Vec3::new(lower.x + half.x, top, half.z) + 0.15;
        let (mut floor_pixels, mut face_pixels) = (0, 0);
        for y in (0..H).step_by(3) {
            for x in (0..W).step_by(3) {
                let (origin, direction) = common::camera_ray(&camera, 45.0, W, H, x, y);
                // Which surface the ray meets first: the front face or the floor.
                let t_face = (lower.z + half.z - origin.z) / direction.z;
                let on_face = origin + t_face * direction;
                let face = t_face > 0.0
                    && (on_face.x - lower.x).abs() < half.x - 0.05
                    && on_face.y > 0.05
                    && on_face.y < 2.0 * half.y - 0.05;
                let t_floor = -origin.y / direction.y;
                let on_floor = origin + t_floor * direction;
                let floor = !face
                    && t_floor > 0.0
                    && on_floor.x.abs() < crane::FLOOR_HALF_SIZE - 0.1
                    && on_floor.z.abs() < crane::FLOOR_HALF_SIZE - 0.1
                    // Not hidden by the crane (its box, arms upright included).
                    && !ray_hits_box(origin, direction, crane_min, crane_max);
                let (surface, point, normal) = match (face, floor) {
                    (true, _) => (crane::LOWER_BODY, on_face, Vec3::Z),
                    (_, true) => (crane::FLOOR, on_floor, Vec3::Y),
                    _ => continue,
                };
                let view = (origin - point).normalize();
                let expected = to_8bit(shade(&surface, &lights, point, normal, view));
                lit_by_headlamp += usize::from(
                    headlamp_on
                        && expected != to_8bit(shade(&surface, &[light], point, normal, view)),
                );
                let got = image.get_pixel(x, y).0;
                for c in 0..3 {
                    assert!(
                        got[c].abs_diff(expected[c]) <= 2,
                        "{name} ({x},{y}) {}: rendered {got:?}, formula {expected:?}",
                        if face { "front face" } else { "floor" }
                    );
                }
                if face {
                    face_pixels += 1;
                } else {
                    floor_pixels += 1;
                    if !on && !headlamp_on {
                        // Light off: Ka·Ia·C, the ambient term alone.
                        let ambient = to_8bit(surface.ka * light.ambient * surface.color);
                        assert_eq!(expected, ambient);
                    }
                }
            }
        }
        // The marker: the light's colour (yellow after `c`), dim grey while the light is off.
        let (mx, my) = common::project_with(&camera, 45.0, W, H, crane::LIGHT_START);
        let marker = if on {
            to_8bit(color)
        } else {
            to_8bit(phong_lab::material::LIGHT_OFF_MARKER_COLOR)
        };
        assert_eq!(
            image.get_pixel(mx, my).0,
            marker,
            "{name}: marker at ({mx},{my})"
        );
        assert!(
            !headlamp_on || lit_by_headlamp > 200,
            "{name}: the headlamp lights {lit_by_headlamp} of the pixels checked"
        );
        assert!(
            floor_pixels > 500 && face_pixels > 20,
            "{name}: {floor_pixels} floor, {face_pixels} face pixels"
        );
    }
}

/// Whether a ray meets an axis-aligned box (the slab test).
fn ray_hits_box(origin: Vec3, direction: Vec3, min: Vec3, max: Vec3) -> bool {
    let inverse = direction.recip();
    let t1 = (min - origin) * inverse;
    let t2 = (max - origin) * inverse;
    let near = t1.min(t2).max_element();
    let far = t1.max(t2).min_element();
    near <= far && far > 0.0
}

fn lit_from_the_side() -> ProbeSettings {
    ProbeSettings {
        light_position: Vec3::new(2.0, 1.5, 3.0),
        light: light(Vec3::new(1.0, 1.0, 0.8), 3.0, Attenuation::InverseDistance),
        surface: SurfaceCoefficients {
            shininess: 24.0,
            ks: 0.7,
            ..SurfaceCoefficients::default()
        },
        ..ProbeSettings::default()
    }
}

#[test]
fn each_term_alone_matches_the_formula() {
    for (terms, ambient, diffuse, specular) in [
        ("ambient", true, false, false),
        ("diffuse", false, true, false),
        ("specular", false, false, true),
        ("ambient,specular", true, false, true),
    ] {
        let options = LightingOptions {
            ambient,
            diffuse,
            specular,
            ..LightingOptions::default()
        };
        let terms_arg = format!("--terms={terms}");
        assert_probe_matches_with(
            &format!("terms-{terms}"),
            lit_from_the_side(),
            &options,
            &[&terms_arg],
        );
    }
}

#[test]
fn blinn_phong_matches_the_formula() {
    let options = LightingOptions {
        specular_model: SpecularModel::BlinnPhong,
        ..LightingOptions::default()
    };
    assert_probe_matches_with(
        "blinn-phong",
        lit_from_the_side(),
        &options,
        &["--specular=blinn-phong"],
    );
}

/// The probe's 16 × 8 UV sphere as the GPU gets it: positions, normals, triangles.
struct CoarseSphere {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    triangles: Vec<[usize; 3]>,
}

fn coarse_sphere() -> CoarseSphere {
    use bevy::math::primitives::Sphere;
    use bevy::mesh::{Indices, Mesh, Meshable, VertexAttributeValues};
    let mesh = Sphere::new(1.0).mesh().uv(16, 8);
    let vec3s = |attribute| match mesh.attribute(attribute) {
        Some(VertexAttributeValues::Float32x3(values)) => values
            .iter()
            .map(|v| Vec3::from_array(*v))
            .collect::<Vec<_>>(),
        _ => panic!("the sphere has float3 positions and normals"),
    };
    let indices: Vec<usize> = match mesh.indices() {
        Some(Indices::U16(i)) => i.iter().map(|&i| i as usize).collect(),
        Some(Indices::U32(i)) => i.iter().map(|&i| i as usize).collect(),
        None => panic!("the sphere is indexed"),
    };
    CoarseSphere {
        positions: vec3s(Mesh::ATTRIBUTE_POSITION),
        normals: vec3s(Mesh::ATTRIBUTE_NORMAL),
        triangles: indices.chunks(3).map(|t| [t[0], t[1], t[2]]).collect(),
    }
}

/// The nearest triangle a ray meets, with its barycentric coordinates.
fn hit_triangle(sphere: &CoarseSphere, origin: Vec3, direction: Vec3) -> Option<(usize, Vec3)> {
    common::nearest_triangle(&sphere.positions, &sphere.triangles, origin, direction)
        .map(|(_, index, barycentric)| (index, barycentric))
}

fn coarse_settings() -> ProbeSettings {
    ProbeSettings {
        light_position: Vec3::new(1.5, 1.5, 3.0),
        light: light(Vec3::ONE, 3.0, Attenuation::InverseDistance),
        sphere: bevy::math::UVec2::new(16, 8),
        ..ProbeSettings::default()
    }
}

fn coarse_args(settings: &ProbeSettings, shading: &str) -> Vec<String> {
    let mut args = probe_args(settings);
    args.push("--sphere=16,8".into());
    args.push(format!("--shading={shading}"));
    args
}

#[test]
fn flat_shading_is_one_colour_per_triangle_from_its_face_normal() {
    use phong_lab::lighting::shade;
    let settings = coarse_settings();
    let image = render("flat-16x8", &coarse_args(&settings, "flat"), SIZE, SIZE);
    let sphere = coarse_sphere();
    let lights = [settings.light.sample(settings.light_position)];
    let camera = settings.camera_position;
    let mut per_triangle: std::collections::HashMap<usize, Vec<[u8; 3]>> = Default::default();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let (origin, direction) = common::pixel_ray(&settings, SIZE, SIZE, x, y);
            let Some((triangle, barycentric)) = hit_triangle(&sphere, origin, direction) else {
                continue;
            };
            // Well inside the triangle: at its edges the rasterizer may pick the neighbour.
            if barycentric.min_element() < 0.08 {
                continue;
            }
            let [a, b, c] = sphere.triangles[triangle];
            let (p0, p1, p2) = (
                sphere.positions[a],
                sphere.positions[b],
                sphere.positions[c],
            );
            let view = camera - p0;
            let mut face = (p1 - p0).cross(p2 - p0).normalize();
            if face.dot(view) < 0.0 {
                face = -face;
            }
            if face.dot(view.normalize()) < 0.3 {
                continue;
            }
            let expected = to_8bit(shade(&settings.surface, &lights, p0, face, view));
            let got = image.get_pixel(x, y).0;
            for ch in 0..3 {
                assert!(
                    got[ch].abs_diff(expected[ch]) <= 2,
                    "({x},{y}) triangle {triangle}: rendered {got:?}, formula at its face {expected:?}"
                );
            }
            per_triangle
                .entry(triangle)
                .or_default()
                .push([got[0], got[1], got[2]]);
        }
    }
    assert!(
        per_triangle.len() > 20,
        "{} triangles checked",
        per_triangle.len()
    );
    for (triangle, colours) in &per_triangle {
        let first = colours[0];
        assert!(
            colours
                .iter()
                .all(|c| (0..3).all(|ch| c[ch].abs_diff(first[ch]) <= 1)),
            "triangle {triangle} is not one colour: {colours:?}"
        );
    }
}

#[test]
fn gouraud_matches_the_vertex_formula_and_misses_a_mid_triangle_highlight() {
    use phong_lab::lighting::shade;
    let sphere = coarse_sphere();
    // Put the highlight at the centre of a triangle that faces the camera: the light sits
    // where the camera's view of that point reflects.
    let settings = coarse_settings();
    let camera = settings.camera_position;
    let centre_of = |t: &[usize; 3]| {
        ((sphere.positions[t[0]] + sphere.positions[t[1]] + sphere.positions[t[2]]) / 3.0)
            .normalize()
    };
    let target = sphere
        .triangles
        .iter()
        .map(centre_of)
        .find(|c| c.dot((camera - *c).normalize()) > 0.6 && c.dot((camera - *c).normalize()) < 0.9)
        .expect("a triangle facing the camera");
    let view = (camera - target).normalize();
    let to_light = 2.0 * target.dot(view) * target - view;
    let settings = ProbeSettings {
        light_position: target + 3.0 * to_light,
        surface: SurfaceCoefficients {
            shininess: 128.0,
            ..SurfaceCoefficients::default()
        },
        ..settings
    };
    let gouraud = render(
        "gouraud-16x8",
        &coarse_args(&settings, "gouraud"),
        SIZE,
        SIZE,
    );
    let phong = render("phong-16x8", &coarse_args(&settings, "phong"), SIZE, SIZE);

    // At the projected vertices the Gouraud colour is the formula at the vertex.
    let lights = [settings.light.sample(settings.light_position)];
    let mut checked = 0;
    for (position, normal) in sphere.positions.iter().zip(&sphere.normals) {
        let view = camera - *position;
        if normal.dot(view.normalize()) < 0.5 {
            continue;
        }
        let (x, y) = common::project(&settings, SIZE, SIZE, *position);
        let expected = to_8bit(shade(&settings.surface, &lights, *position, *normal, view));
        let got = gouraud.get_pixel(x, y).0;
        for ch in 0..3 {
            assert!(
                got[ch].abs_diff(expected[ch]) <= 4,
                "vertex {position} at ({x},{y}): rendered {got:?}, formula {expected:?}"
            );
        }
        checked += 1;
    }
    assert!(checked >= 8, "{checked} vertices checked");

    // The highlight in the middle of the triangle: Phong shows it, Gouraud cannot (its
    // vertices are far from the mirror direction).
    let (x, y) = common::project(&settings, SIZE, SIZE, target);
    let sum = |p: [u8; 3]| p.iter().map(|&c| c as u32).sum::<u32>();
    let (phong_px, gouraud_px) = (phong.get_pixel(x, y).0, gouraud.get_pixel(x, y).0);
    assert!(
        sum(phong_px) > sum(gouraud_px) + 150,
        "at the highlight ({x},{y}): Phong {phong_px:?}, Gouraud {gouraud_px:?}"
    );
}

/// The first sphere of `spheres` (centre, radius) a ray meets, with the distance along it.
fn first_sphere_hit(
    origin: Vec3,
    direction: Vec3,
    spheres: &[(Vec3, f32)],
) -> Option<(usize, f32)> {
    spheres
        .iter()
        .enumerate()
        .filter_map(|(index, (centre, radius))| {
            let to_centre = *centre - origin;
            let along = to_centre.dot(direction);
            let miss = to_centre.length_squared() - along * along;
            let inside = radius * radius - miss;
            (inside >= 0.0 && along - inside.sqrt() > 0.0).then(|| (index, along - inside.sqrt()))
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// Lab 22's scene with the snow stopped in its first frame (so every flake is where the seed
/// put it) and the light yellow: the floor and the flakes against the CPU formula, and the
/// marker in the light's colour.
#[test]
fn snow_floor_and_flakes_match_the_formula_and_the_marker_shows_the_light_colour() {
    use phong_lab::{lighting::shade, scenes::snow};
    const W: u32 = 640;
    const H: u32 = 480;
    let name = "snow";
    let state_path = out_path(name).with_extension("json");
    let args = [
        "--keys=Space c".to_string(),
        format!("--state={}", state_path.display()),
    ];
    let image = render_scene("snow", name, &args, W, H);
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&state_path).unwrap()).unwrap();
    assert_eq!(state["snow"]["falling"], false);
    assert_eq!(
        json_vec3(&state["light"]["color"]),
        Vec3::new(1.0, 1.0, 0.0)
    );
    let camera = solar_camera(&state);
    let light_position = json_vec3(&state["light"]["position"]);
    let light = PhongLight {
        color: json_vec3(&state["light"]["color"]),
        intensity: state["light"]["intensity"].as_f64().unwrap() as f32,
        ..PhongLight::default()
    }
    .sample(light_position);

    // Every sphere of the scene, as the state and the seed place them; the marker too.
    let flakes = snow::SNOWFALL.layout();
    let mut spheres: Vec<(Vec3, f32)> = flakes
        .iter()
        .map(|(place, _)| (place.translation, place.scale.x))
        .collect();
    let flake_count = spheres.len();
    spheres.push((body_position(&state, "centre"), snow::CENTRE_RADIUS));
    for spec in snow::ORBITERS {
        spheres.push((body_position(&state, spec.name), spec.radius));
    }
    spheres.push((light_position, 0.12));

    // Spheres a little larger than they are, so that edge pixels are left out.
    let grown: Vec<(Vec3, f32)> = spheres.iter().map(|(c, r)| (*c, r * 1.3 + 0.02)).collect();
    assert_eq!(
        snow::FLAKE_MESH,
        (16, 8),
        "the reference mesh is the flakes' own"
    );
    let flake_mesh = coarse_sphere();
    let (mut floor_pixels, mut flake_pixels) = (0, 0);
    let mut worst_flake = 0;
    for y in 0..H {
        for x in 0..W {
            let (origin, direction) = common::camera_ray(&camera, 45.0, W, H, x, y);
            let t_floor = (snow::FLOOR_Y - origin.y) / direction.y;
            let on_floor = origin + t_floor * direction;
            let floor_hit = t_floor > 0.0
                && on_floor.x.abs() < snow::FLOOR_HALF_SIZE - 0.05
                && on_floor.z.abs() < snow::FLOOR_HALF_SIZE - 0.05;
            let got = image.get_pixel(x, y).0;
            match first_sphere_hit(origin, direction, &grown) {
                None if floor_hit && y % 2 == 0 && x % 2 == 0 => {
                    let view = (origin - on_floor).normalize();
                    let expected = to_8bit(shade(&snow::FLOOR, &[light], on_floor, Vec3::Y, view));
                    for c in 0..3 {
                        assert!(
                            got[c].abs_diff(expected[c]) <= 2,
                            "floor ({x},{y}): rendered {got:?}, formula {expected:?}"
                        );
                    }
                    floor_pixels += 1;
                }
                Some((index, t)) if index < flake_count && (!floor_hit || t < t_floor) => {
                    // The flake as the GPU draws it: the 16×8 UV sphere scaled to its radius,
                    // its normals interpolated (Phong shading).
                    let (centre, radius) = spheres[index];
                    let local_origin = (origin - centre) / radius;
                    let Some((triangle, weights)) =
                        hit_triangle(&flake_mesh, local_origin, direction)
                    else {
                        continue;
                    };
                    let [a, b, c] = flake_mesh.triangles[triangle];
                    let local = weights.x * flake_mesh.positions[a]
                        + weights.y * flake_mesh.positions[b]
                        + weights.z * flake_mesh.positions[c];
                    let normal = (weights.x * flake_mesh.normals[a]
                        + weights.y * flake_mesh.normals[b]
                        + weights.z * flake_mesh.normals[c])
                        .normalize();
                    // Well inside the flake's disc: a pixel's centre ray, not its coverage.
                    if normal.dot(-direction) < 0.6 {
                        continue;
                    }
                    let point = centre + radius * local;
                    let view = (origin - point).normalize();
                    let expected = to_8bit(shade(&snow::FLAKE, &[light], point, normal, view));
                    for c in 0..3 {
                        worst_flake = worst_flake.max(got[c].abs_diff(expected[c]));
                    }
                    flake_pixels += 1;
                }
                _ => {}
            }
        }
    }
    assert!(
        worst_flake <= 2,
        "a flake pixel is {worst_flake}/255 off the formula"
    );
    assert!(
        floor_pixels > 5000 && flake_pixels > 100,
        "{floor_pixels} floor, {flake_pixels} flake pixels"
    );
    let (mx, my) = common::project_with(&camera, 45.0, W, H, light_position);
    assert_eq!(
        image.get_pixel(mx, my).0,
        [255, 255, 0],
        "marker at ({mx},{my})"
    );
}

/// `phong-lab bench` on a tiny case, for each material and a textured one: one line of JSON
/// with every field.
/// (No timing is asserted: that is what `benches/run.sh` measures.)
#[test]
fn the_bench_command_prints_one_json_line_with_every_field() {
    for (material, texture) in [
        ("phong", None),
        ("standard", None),
        ("unlit", None),
        ("phong", Some("checker")),
    ] {
        let texture_args = texture.map(|t| vec!["--texture", t, "--filter", "mipmap"]);
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args([
                "bench", "--bodies", "4", "--frames", "3", "--width", "64", "--height", "64",
            ])
            .args(["--material", material])
            .args(texture_args.unwrap_or_default())
            .output()
            .expect("the phong-lab binary runs");
        assert!(
            output.status.success(),
            "bench {material}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let stdout = String::from_utf8(output.stdout).unwrap();
        assert_eq!(stdout.lines().count(), 1, "{stdout}");
        let line: serde_json::Value = serde_json::from_str(stdout.trim()).expect("JSON");
        assert_eq!(line["material"], material);
        assert_eq!(line["shading"], "phong");
        assert_eq!(
            (&line["bodies"], &line["lights"], &line["frames"]),
            (&4.into(), &1.into(), &3.into())
        );
        assert_eq!((&line["width"], &line["height"]), (&64.into(), &64.into()));
        assert!(!line["adapter"].as_str().unwrap().is_empty());
        for field in ["first_frame_ms", "median_frame_ms", "p95_frame_ms"] {
            let ms = line[field].as_f64().unwrap_or(-1.0);
            assert!(ms > 0.0, "{field}: {ms}");
        }
        assert!(line["p95_frame_ms"].as_f64() >= line["median_frame_ms"].as_f64());
        let expected_texture = texture.map(|t| format!("{t} (mipmap)"));
        assert_eq!(line["texture"], serde_json::json!(expected_texture));
        assert_eq!(
            (&line["light_kind"], &line["lighting"]),
            (&"point".into(), &true.into())
        );
        assert_eq!(line["compare"], false);
        assert_eq!(
            (&line["formula"], &line["render_scale"]),
            (&serde_json::Value::Null, &1.0.into())
        );
        assert_eq!(line["record"], serde_json::Value::Null);
        assert!(line["rss_growth_kib"].is_i64(), "{line}");
        assert_eq!(line.as_object().unwrap().len(), 19, "{line}");
    }
    // A lab scene as the window draws it, at a render scale.
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args([
            "bench", "--scene", "crane", "--frames", "3", "--width", "64", "--height", "36",
        ])
        .args(["--render-scale", "0.5"])
        .output()
        .expect("the phong-lab binary runs");
    assert!(output.status.success() && output.stderr.is_empty());
    let stdout = String::from_utf8(output.stdout).unwrap();
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    let line: serde_json::Value = serde_json::from_str(stdout.trim()).expect("JSON");
    assert_eq!(
        (&line["scene"], &line["render_scale"]),
        (&"crane".into(), &0.5.into())
    );
    assert!(
        line["median_frame_ms"].as_f64().unwrap_or(-1.0) > 0.0,
        "{line}"
    );
    // `auto`: the window's scale for the size, below 1 for a full-HD frame on a CPU adapter
    // (more pixels than it draws on any count of threads), 1 on a GPU.
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args(["bench", "--scene", "solar", "--frames", "1"])
        .args([
            "--width",
            "1920",
            "--height",
            "1080",
            "--render-scale",
            "auto",
        ])
        .output()
        .expect("the phong-lab binary runs");
    assert!(output.status.success() && output.stderr.is_empty());
    let line: serde_json::Value = serde_json::from_slice(&output.stdout).expect("one JSON line");
    let adapter = line["adapter"].as_str().unwrap_or_default();
    let software = ["llvmpipe", "lavapipe", "SwiftShader"]
        .iter()
        .any(|name| adapter.contains(name));
    let scale = line["render_scale"].as_f64().unwrap_or(-1.0);
    if software {
        assert!((0.25..=0.5).contains(&scale), "{adapter}: {scale}");
    } else {
        assert_eq!(scale, 1.0, "{adapter}");
    }
}

/// The largest values the command line accepts, with the light on the sphere (d → 0 there):
/// the shader and the CPU formula saturate alike, and no pixel is NaN-black. Ka = 100 alone
/// saturates every channel the colour has; the light off leaves the ambient term.
#[test]
fn the_largest_accepted_values_saturate_as_the_formula_does() {
    use phong_lab::lighting::limits::{COEFFICIENT, INTENSITY, SHININESS};
    for (name, on) in [("extreme-on", true), ("extreme-off", false)] {
        let mut light = light(Vec3::ONE, *INTENSITY.end(), Attenuation::InverseDistance);
        light.on = on;
        let settings = ProbeSettings {
            light_position: Vec3::new(0.0, 0.0, 1.0),
            light,
            surface: SurfaceCoefficients {
                color: Vec3::new(1.0, 0.5, 0.0),
                ka: *COEFFICIENT.end(),
                kd: *COEFFICIENT.end(),
                ks: *COEFFICIENT.end(),
                shininess: *SHININESS.end(),
            },
            ..ProbeSettings::default()
        };
        let rendered = render(name, &probe_args(&settings), SIZE, SIZE);
        let reference = probe_reference(&settings, SIZE, SIZE);
        let mut compared = 0;
        for (index, expected) in reference.pixels.iter().enumerate() {
            let Some((expected, _)) = expected else {
                continue;
            };
            let got = rendered
                .get_pixel(index as u32 % SIZE, index as u32 / SIZE)
                .0;
            assert_eq!(*expected, [255, 255, 0], "{name}: the formula saturates");
            assert_eq!(got, *expected, "{name}: pixel {index}");
            compared += 1;
        }
        assert!(compared > 1000, "{name}: {compared}");
    }
}

/// Every key of every scene, scene switches and the lab's keys, played through `render`: the
/// log has no warning or error from the app or Bevy (the adapter's "software rendering" notice
/// aside, which is about this machine, not the app).
#[test]
fn every_key_of_every_scene_and_every_switch_logs_no_warning() {
    use phong_lab::{
        input::keymap::Binding,
        scenes::{crane, kit::light_keys, snow, solar, texture_lab, winter},
    };
    fn tokens<A>(keys: &[Binding<A>]) -> String {
        keys.iter()
            .map(|binding| format!("{} wait=2 ", binding.key.token()))
            .collect()
    }
    let scenes = [
        tokens(&light_keys(solar::LIGHT_KEYS)) + &tokens(solar::SOLAR_KEYS),
        tokens(&light_keys(crane::LIGHT_KEYS)) + &tokens(crane::CRANE_KEYS),
        tokens(&light_keys(snow::LIGHT_KEYS)) + &tokens(snow::SNOW_KEYS),
        tokens(texture_lab::TEXTURE_LAB_KEYS),
        tokens(winter::WINTER_LIGHT_KEYS) + &tokens(winter::WINTER_KEYS),
        String::new(),
    ];
    // Solar → crane → snow → texture → winter → probe → solar, each scene's keys pressed in it; the
    // shading modes and the specular model switched in each.
    let mut script = String::new();
    for keys in &scenes {
        script += keys;
        script += "F3 wait=2 F3 wait=2 F3 wait=2 F4 wait=2 F4 wait=2 Tab wait=3 ";
    }
    let out = out_path("log-check");
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args([
            "render", "--scene", "solar", "--width", "64", "--height", "48",
        ])
        .arg(format!("--keys={script}"))
        .arg("--out")
        .arg(&out)
        .output()
        .expect("the phong-lab binary runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert_eq!(stderr, "", "a successful render writes nothing on stderr");
}

/// The commands a script runs, as on a server or in CI (no `XDG_RUNTIME_DIR`): each succeeds
/// and writes nothing on stderr but what was asked for (`keys` and `bench` print on stdout).
#[test]
fn successful_commands_are_quiet_without_xdg_runtime_dir() {
    let out = out_path("quiet");
    let state = out.with_extension("json");
    let (out, state) = (out.display().to_string(), state.display().to_string());
    for args in [
        vec!["render", "--width=32", "--height=24", "--out", &out],
        vec![
            "render",
            "--scene=crane",
            "--width=32",
            "--height=24",
            "--out",
            &out,
            "--keys=b wait=3",
            "--state",
            &state,
        ],
        vec!["keys", "--lang=en"],
        vec![
            "bench",
            "--bodies=4",
            "--material=phong",
            "--frames=2",
            "--width=32",
            "--height=32",
        ],
        vec![
            "bench",
            "--bodies=4",
            "--material=standard",
            "--light-kind=spot",
            "--frames=2",
            "--width=32",
            "--height=32",
        ],
        vec![
            "render",
            "--scene=winter",
            "--width=32",
            "--height=24",
            "--out",
            &out,
            "--keys=d f wait=2",
        ],
    ] {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args(&args)
            .env_remove("XDG_RUNTIME_DIR")
            .output()
            .expect("the phong-lab binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.success(), "{args:?}: {stderr}");
        assert_eq!(stderr, "", "{args:?} wrote on stderr");
        if args[0] != "render" {
            assert!(!output.stdout.is_empty(), "{args:?} printed nothing");
        }
    }
}

/// A scene name that is not there is refused before any GPU work: even without a Vulkan
/// driver the answer is the one line about the name (status 2), not the missing driver.
#[test]
fn an_unknown_scene_is_refused_before_the_gpu_is_looked_for() {
    let out = out_path("nowhere");
    for args in [
        vec![
            "render".to_string(),
            "--scene=nowhere".into(),
            "--width=8".into(),
            "--height=8".into(),
            format!("--out={}", out.display()),
        ],
        vec!["--scene=nowhere".to_string()],
    ] {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args(&args)
            .env("VK_ICD_FILENAMES", "/nonexistent.json")
            .env("DISPLAY", ":99")
            .env_remove("XDG_RUNTIME_DIR")
            .output()
            .expect("the phong-lab binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(
            stderr.trim_end(),
            "error: invalid value for '--scene': unknown scene 'nowhere'; the scenes are solar, crane, snow, texture, winter, probe",
            "{args:?}"
        );
    }
}

/// README's "Extend it": the example's own scene through the whole command line, as
/// `cargo run --release --example my_scene -- render --scene my_scene … --keys "g wait=30"
/// --state s.json` runs it (the example binary `cargo test` built, with exactly those
/// arguments): its key reaches its scene, its `--state` field says so, and the log is empty.
#[test]
fn an_outside_scene_gets_render_keys_and_state_through_main_with() {
    let example = std::env::current_exe()
        .unwrap()
        .parent()
        .and_then(|deps| deps.parent())
        .map(|profile| profile.join("examples").join("my_scene"))
        .unwrap();
    assert!(
        example.exists(),
        "{} is built by cargo test",
        example.display()
    );
    let out = out_path("my_scene");
    let state = out.with_extension("json");
    let run = |args: &[&str]| {
        Command::new(&example)
            .args(args)
            .env_remove("XDG_RUNTIME_DIR")
            .output()
            .expect("the example runs")
    };
    let output = run(&[
        "render",
        "--scene",
        "my_scene",
        "--width",
        "160",
        "--height",
        "120",
        "--out",
        &out.display().to_string(),
        "--keys",
        "g wait=30",
        "--state",
        &state.display().to_string(),
    ]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert_eq!(stderr, "");
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&state).unwrap()).unwrap();
    assert_eq!(state["scene"], "my_scene");
    assert_eq!(state["cube"]["spinning"], true, "{state}");
    // `g` starts the spin at 1 rad/s; 30 frames of 1/60 s and the key's own are about 0.5 rad.
    let yaw = state["cube"]["yaw_deg"].as_f64().unwrap();
    assert!((25.0..35.0).contains(&yaw), "{yaw}");
    let image = image::open(&out).unwrap().into_rgb8();
    let lit = image
        .pixels()
        .filter(|p| p.0.iter().any(|&c| c > 20))
        .count();
    assert!(lit > 1000, "the cube is drawn: {lit} lit pixels");
    // `--compare` splits the outside scene's camera too, without its code doing anything:
    // three views of the cube, the flat one (a colour per triangle) unlike the Phong one.
    let split = out_path("my_scene-compare");
    let output = run(&[
        "render",
        "--scene=my_scene",
        "--width=480",
        "--height=120",
        "--compare",
        "--out",
        &split.display().to_string(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let split = image::open(&split).unwrap().into_rgb8();
    let third = |index: u32| -> Vec<[u8; 3]> {
        (0..120)
            .flat_map(|y| (0..160).map(move |x| (x, y)))
            .map(|(x, y)| split.get_pixel(x + 160 * index, y).0)
            .collect()
    };
    let lit_in = |pixels: &[[u8; 3]]| pixels.iter().filter(|p| p.iter().any(|&c| c > 20)).count();
    for index in 0..3 {
        assert!(lit_in(&third(index)) > 1000, "view {index} shows the cube");
    }
    // Each of flat and Gouraud shading differs from Phong's over a good part of the cube
    // (flat: one value per triangle; Gouraud: the highlight interpolated from the corners).
    let phong = third(2);
    for (index, mode) in [(0, "flat"), (1, "Gouraud")] {
        let apart = third(index)
            .iter()
            .zip(&phong)
            .filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > 2))
            .count();
        assert!(
            apart > lit_in(&phong) / 20,
            "{mode} and Phong shading differ on {apart} pixels only"
        );
    }
    // The student's formula lights the outside scene as it lights the built-in ones.
    let lit = out_path("my_scene-formula");
    let formula_state = lit.with_extension("json");
    let output = run(&[
        "render",
        "--scene=my_scene",
        "--width=160",
        "--height=120",
        "--formula=tests/exercises/04-distance.wgsl",
        "--out",
        &lit.display().to_string(),
        "--state",
        &formula_state.display().to_string(),
    ]);
    assert!(output.status.success() && output.stderr.is_empty());
    let state: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&formula_state).unwrap()).unwrap();
    assert_eq!(state["formula"]["in_use"], "student", "{state}");
    // `keys` lists the example's scene in Korean too (its own table of texts).
    let keys = run(&["keys", "--scene", "my_scene", "--lang", "ko"]);
    let tables = String::from_utf8_lossy(&keys.stdout);
    assert!(keys.status.success() && keys.stderr.is_empty());
    assert!(
        tables.contains("`g`") && tables.contains("회전 / 멈춤"),
        "{tables}"
    );
    // A mistyped name lists the example's scene among the others.
    let wrong = run(&[
        "render",
        "--scene",
        "my_scen",
        "--width=8",
        "--height=8",
        "--out=x.png",
    ]);
    assert_eq!(wrong.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&wrong.stderr).contains("probe, my_scene"));
    // The grader, through the outside crate's own binary (its worker process is that binary).
    let graded = run(&["check", "tests/exercises/01-ambient.wgsl", "--json"]);
    assert_eq!(
        graded.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&graded.stderr)
    );
    assert!(
        graded.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&graded.stderr)
    );
    let result: serde_json::Value = serde_json::from_slice(&graded.stdout).unwrap();
    assert_eq!(result["pass"], true, "{result}");
}

/// Without a Vulkan driver (the ICD file points nowhere) every command says what to install in
/// one `error:` line and exits with status 3: no panic, no backtrace, nothing written.
#[test]
fn without_a_gpu_every_command_says_what_to_install() {
    let out = out_path("no-gpu");
    let _ = std::fs::remove_file(&out);
    let out = out.display().to_string();
    for args in [
        vec![
            "render",
            "--width",
            "8",
            "--height",
            "8",
            "--out",
            out.as_str(),
        ],
        vec![
            "bench",
            "--bodies",
            "1",
            "--material",
            "phong",
            "--frames",
            "1",
        ],
        vec!["--scene", "snow"],
        vec!["check", "tests/exercises/04-distance.wgsl"],
    ] {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args(&args)
            .env("VK_ICD_FILENAMES", "/nonexistent.json")
            .env("DISPLAY", ":99")
            .output()
            .expect("the phong-lab binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(3), "{args:?}: {stderr}");
        let ours: Vec<&str> = stderr
            .lines()
            .filter(|l| l.starts_with("error: no GPU"))
            .collect();
        assert_eq!(ours.len(), 1, "{args:?}: {stderr}");
        assert!(ours[0].contains("mesa-vulkan-drivers"), "{}", ours[0]);
        assert!(
            !stderr.contains("panicked") && !stderr.contains("backtrace"),
            "{stderr}"
        );
    }
    assert!(!std::path::Path::new(&out).exists(), "nothing is written");
}

/// `phong-lab keys` prints from the keymaps and needs no GPU: it answers even without a
/// Vulkan driver, in the language asked for, and a bad scene or language is one line, exit 2.
#[test]
fn keys_prints_markdown_in_either_language_without_a_gpu() {
    let keys = |args: &[&str]| {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .arg("keys")
            .args(args)
            .env("VK_ICD_FILENAMES", "/nonexistent.json")
            .output()
            .expect("the phong-lab binary runs");
        (
            output.status.code(),
            String::from_utf8_lossy(&output.stdout).into_owned(),
            String::from_utf8_lossy(&output.stderr).into_owned(),
        )
    };
    let hangul = |text: &str| text.chars().any(phong_lab::text::is_hangul);
    let (code, korean, _) = keys(&["--lang", "ko", "--scene", "snow"]);
    assert_eq!(code, Some(0));
    assert!(
        korean.starts_with("### 눈 내리는 장면 (실습 22) — `--scene snow`"),
        "{korean}"
    );
    assert!(
        korean.contains("| `n` / `f` |") && hangul(&korean),
        "{korean}"
    );
    let (code, english, _) = keys(&["--lang", "en"]);
    assert_eq!(code, Some(0));
    assert!(
        !hangul(&english) && english.contains("| `Tab` | next scene |"),
        "{english}"
    );
    for bad in [&["--scene", "moon"][..], &["--lang", "fr"][..]] {
        let (code, stdout, stderr) = keys(bad);
        assert_eq!(code, Some(2), "{bad:?}");
        assert!(stdout.is_empty(), "{bad:?}: {stdout}");
        assert_eq!(stderr.lines().count(), 1, "{bad:?}: {stderr}");
        assert!(stderr.starts_with("error: "), "{bad:?}: {stderr}");
    }
}

/// The peak resident memory of a `render` process (Linux: `VmHWM`, polled while it runs).
fn peak_rss_kib(args: &[String]) -> u64 {
    let mut child = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args(args)
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("the phong-lab binary runs");
    let status_path = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    loop {
        if let Ok(status) = std::fs::read_to_string(&status_path)
            && let Some(line) = status.lines().find(|l| l.starts_with("VmHWM:"))
        {
            let kib: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
            peak = peak.max(kib);
        }
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success());
            return peak;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// The peak memory of a `render` of `frames` frames with `keys` before them, and `extra`
/// arguments.
fn soak_peak_kib(scene: &str, width: u32, keys: &str, frames: u32, extra: &[&str]) -> u64 {
    let out = out_path(&format!("soak-{scene}-{}-{frames}", extra.join("")));
    let mut args = vec![
        "render".to_string(),
        format!("--scene={scene}"),
        format!("--width={width}"),
        "--height=48".into(),
        format!("--out={}", out.display()),
        format!("--keys={keys} wait={frames}"),
    ];
    args.extend(extra.iter().map(|a| a.to_string()));
    peak_rss_kib(&args)
}

/// The render of `long` frames peaks within 5 % of the render of `short`: nothing grows
/// frame by frame.
fn assert_no_growth(scene: &str, width: u32, keys: &str, [short, long]: [u32; 2], extra: &[&str]) {
    let (a, b) = (
        soak_peak_kib(scene, width, keys, short, extra),
        soak_peak_kib(scene, width, keys, long, extra),
    );
    assert!(a > 0, "the peak was read");
    assert!(
        (b as f64) <= a as f64 * 1.05,
        "{scene} {extra:?}: {long} frames peak at {b} KiB, {short} frames at {a} KiB"
    );
}

/// A ten times longer run (3,000 frames with the light revolving) peaks within 5% of the
/// memory of a 300-frame one.
#[test]
fn a_long_render_uses_no_more_memory_than_a_short_one() {
    assert_no_growth("solar", 64, "r Space", [300, 3000], &[]);
}

/// Gouraud shading evaluates the formula per vertex, and the side-by-side views draw every
/// mode at once: in a scene that moves (the snow falling, the light revolving), 1,500 frames
/// of either peak within 5 % of 300 frames, as Phong shading does. (lavapipe once compiled
/// the stages again every frame while they branched on the view's uniform: 764 MB against
/// 2.7 GB in Gouraud shading; docs/lavapipe-memory.md.)
#[test]
fn long_renders_in_gouraud_shading_and_side_by_side_keep_their_memory() {
    assert_no_growth("snow", 64, "r", [300, 1500], &["--shading=gouraud"]);
    assert_no_growth("snow", 66, "r", [300, 1500], &["--compare"]);
}

/// 8 × 4 texels, each its own colour (none black), written as a PNG for `--texture FILE`.
fn small_texture() -> (PathBuf, phong_lab::texture::Texture) {
    let bytes: Vec<u8> = (0..32u32)
        .flat_map(|i| {
            [
                (37 * i + 40) % 256,
                (91 * i + 60) % 256,
                (53 * i + 80) % 256,
                255,
            ]
            .map(|c| c as u8)
        })
        .collect();
    let path = out_path("small-texture");
    image::RgbaImage::from_raw(8, 4, bytes.clone())
        .unwrap()
        .save(&path)
        .unwrap();
    (path, phong_lab::texture::Texture::from_rgba8(8, 4, &bytes))
}

/// The probe lit from the side, with a white object so that `C` is the texel.
fn textured_settings() -> ProbeSettings {
    ProbeSettings {
        light_position: Vec3::new(2.0, 3.0, 4.0),
        light: light(Vec3::ONE, 4.0, Attenuation::InverseDistance),
        surface: SurfaceCoefficients {
            color: Vec3::ONE,
            ks: 0.5,
            shininess: 32.0,
            ..SurfaceCoefficients::default()
        },
        sphere: bevy::math::UVec2::new(48, 24),
        ..ProbeSettings::default()
    }
}

/// Renders the textured probe and holds it to the untextured parity bar against the textured
/// reference: 99.5 % of the interior pixels within 2/255, none beyond 16/255.
fn assert_textured_probe_matches(
    name: &str,
    texture_arg: &str,
    texture: &phong_lab::texture::Texture,
    filter: phong_lab::texture::TextureFilter,
    size: u32,
) {
    let settings = textured_settings();
    let mut args = probe_args(&settings);
    args.push("--sphere=48,24".into());
    args.push(format!("--texture={texture_arg}"));
    args.push(format!("--filter={}", phong_lab::text::value_name(filter)));
    let rendered = render(name, &args, size, size);
    let reference = common::textured_probe_reference(&settings, texture, filter, size, size);
    assert_meets_the_parity_bar(name, &reference, &rendered);
}

#[test]
fn textured_parity_nearest_and_linear_magnified() {
    use phong_lab::texture::TextureFilter;
    let (path, texture) = small_texture();
    let path = path.display().to_string();
    // 8 texels round the sphere: each covers some 40 pixels across.
    for filter in [TextureFilter::Nearest, TextureFilter::Linear] {
        let name = format!("texture-magnified-{}", phong_lab::text::value_name(filter));
        assert_textured_probe_matches(&name, &path, &texture, filter, 200);
    }
}

#[test]
fn textured_parity_nearest_and_linear_minified() {
    use phong_lab::texture::{TextureFilter, builtin};
    let earth = builtin("earth").unwrap();
    // 720 texels round a sphere some 230 pixels round: about 3 texels a pixel.
    for filter in [TextureFilter::Nearest, TextureFilter::Linear] {
        let name = format!("texture-minified-{}", phong_lab::text::value_name(filter));
        assert_textured_probe_matches(&name, "earth", &earth, filter, 100);
    }
}

/// With the lighting off (`Ka = 1`, the light off: I = 1) and `nearest`, a pixel is `C`, and
/// `C` is a texel: every pixel of the sphere is one of the texture's texels byte for byte.
#[test]
fn unlit_nearest_pixels_are_the_texels_bytes() {
    let (path, texture) = small_texture();
    let texels: Vec<[u8; 3]> = texture.levels()[0]
        .texels
        .iter()
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let rendered = render(
        "texture-unlit",
        &[
            format!("--texture={}", path.display()),
            "--filter=nearest".into(),
            "--ka=1".into(),
            "--light-off".into(),
            "--object-color=1,1,1".into(),
        ],
        SIZE,
        SIZE,
    );
    let sphere: Vec<[u8; 3]> = rendered
        .pixels()
        .map(|p| p.0)
        .filter(|p| *p != [0, 0, 0])
        .collect();
    assert!(sphere.len() > 3000, "{} sphere pixels", sphere.len());
    let strangers: Vec<_> = sphere.iter().filter(|p| !texels.contains(p)).collect();
    assert!(
        strangers.is_empty(),
        "not texels: {:?}",
        &strangers[..strangers.len().min(5)]
    );
    // And the half of the texture that faces the camera is seen: half of its 8 columns, all
    // 4 rows.
    let seen = texels.iter().filter(|t| sphere.contains(t)).count();
    assert!(seen >= 16, "{seen} of 32 texels");
}

/// A bad `--texture` gets one line and exit status 2 before any GPU work.
#[test]
fn a_texture_that_is_not_a_png_is_refused() {
    let readme = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    for (texture, expected) in [
        (readme, "not a PNG image"),
        ("/no/such/file.png", "No such file"),
    ] {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args(["render", "--width=8", "--height=8", "--out=x.png"])
            .arg(format!("--texture={texture}"))
            .env("VK_ICD_FILENAMES", "/nonexistent.json")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(
            stderr.starts_with("error: invalid value for '--texture'") && stderr.contains(expected),
            "{stderr}"
        );
    }
}

/// How many pixels of a 160 × 160 third may differ by 1/255 from the single-mode render, for
/// flat, Gouraud and Phong shading: the same formula code, chosen at run time instead of when
/// the pipeline is built, may round a few pixels the other way. Measured: flat 0 and 0
/// (probe, crane), Gouraud 74 of the probe's 4,588 lit pixels and 1 of the crane's 14,998,
/// Phong 0 and 1; each by 1/255.
const COMPARE_ROUNDING: [usize; 3] = [0, 100, 2];

/// `render --compare`: one PNG three views wide, each third what a single-mode render of that
/// size draws, pixel for pixel but for `COMPARE_ROUNDING`. `--state` is unchanged by
/// `--compare`.
#[test]
fn compare_draws_each_mode_in_its_third_as_a_single_mode_render_does() {
    for scene in ["probe", "crane"] {
        let extra: Vec<String> = match scene {
            "probe" => vec!["--sphere=16,8".into(), "--light-pos=2,2,4".into()],
            _ => vec!["--keys=n wait=20 n".into()],
        };
        let state = |name: &str| out_path(name).with_extension("json");
        let with_state = |name: &str, more: &[&str]| {
            let mut args = extra.clone();
            args.push(format!("--state={}", state(name).display()));
            args.extend(more.iter().map(|a| a.to_string()));
            args
        };
        let name = format!("compare-{scene}");
        let split = render_scene(scene, &name, &with_state(&name, &["--compare"]), 480, 160);
        assert_eq!(split.dimensions(), (480, 160));
        for (index, mode) in ["flat", "gouraud", "phong"].iter().enumerate() {
            let single_name = format!("compare-{scene}-{mode}");
            let shading = format!("--shading={mode}");
            let args = with_state(&single_name, &[&shading]);
            let single = render_scene(scene, &single_name, &args, 160, 160);
            let (mut differing, mut worst) = (0, 0);
            for (x, y, pixel) in single.enumerate_pixels() {
                let got = split.get_pixel(x + 160 * index as u32, y);
                let d = (0..3).map(|c| got[c].abs_diff(pixel[c])).max().unwrap();
                differing += usize::from(d > 0);
                worst = worst.max(d);
            }
            let lit = single.pixels().filter(|p| p.0 != [0, 0, 0]).count();
            assert!(lit > 1000, "{scene} {mode}: {lit} lit pixels");
            let allowed = COMPARE_ROUNDING[index];
            assert!(
                differing <= allowed && worst <= u8::from(allowed > 0),
                "{scene} {mode}: {differing} pixels differ (at most {allowed}), by up to {worst}"
            );
            let mut a: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(state(&name)).unwrap()).unwrap();
            let mut b: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(state(&single_name)).unwrap())
                    .unwrap();
            // The switches themselves differ (`lighting`: compare, the mode); nothing else may.
            assert_eq!(a["lighting"]["compare"], true);
            assert_eq!(b["lighting"]["shading"], *mode);
            for report in [&mut a, &mut b] {
                report.as_object_mut().unwrap().remove("frame");
                report.as_object_mut().unwrap().remove("lighting");
            }
            assert_eq!(a, b, "{scene}: --compare leaves --state as it is");
        }
    }
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args([
            "render",
            "--compare",
            "--width=100",
            "--height=50",
            "--out=x.png",
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--width") && stderr.trim_end().lines().count() == 1,
        "{stderr}"
    );
}

/// `phong-lab COMMAND` with `args`, its exit status, stdout and stderr.
fn phong_lab(command: &str, args: &[&str]) -> (i32, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .arg(command)
        .args(args)
        .output()
        .expect("the phong-lab binary runs");
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// `phong-lab check` with `args`, its exit status, stdout and stderr.
fn check(args: &[&str]) -> (i32, String, String) {
    phong_lab("check", args)
}

/// Each `--json` line of a check, by file name.
fn check_results(stdout: &str) -> Vec<(String, serde_json::Value)> {
    stdout
        .lines()
        .map(|line| {
            let value: serde_json::Value =
                serde_json::from_str(line).expect("one JSON object a line");
            let file = value["file"].as_str().unwrap_or_default();
            let name = std::path::Path::new(file)
                .file_name()
                .unwrap()
                .to_string_lossy()
                .to_string();
            (name, value)
        })
        .collect()
}

/// A file checked after others of its exercise (which draws only its own view beside the
/// views kept from the first file) is drawn and told exactly what it is when checked alone:
/// the same JSON line and the same PNGs, byte for byte, for a lit and a textured exercise.
#[test]
fn a_file_checked_after_others_is_drawn_as_when_it_is_alone() {
    let folder = out_path("checked-after-others");
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(&folder).unwrap();
    let files = [
        ("tests/exercises/04-distance.wgsl", "04-a-right.wgsl"),
        ("tests/exercises/mistakes/04-no-ks.wgsl", "04-b-wrong.wgsl"),
        ("tests/exercises/06-texture.wgsl", "06-a-right.wgsl"),
        (
            "tests/exercises/mistakes/06-no-texel.wgsl",
            "06-b-wrong.wgsl",
        ),
    ];
    for (from, to) in files {
        std::fs::copy(from, folder.join(to)).unwrap();
    }
    let (together, alone) = (out_path("checked-together"), out_path("checked-alone"));
    for out in [&together, &alone] {
        let _ = std::fs::remove_dir_all(out);
    }
    let out_arg = |out: &PathBuf| out.to_str().unwrap().to_string();
    let (_, stdout, stderr) = check(&[
        folder.to_str().unwrap(),
        "--json",
        "--out",
        &out_arg(&together),
    ]);
    assert!(stderr.is_empty(), "{stderr}");
    let results = check_results(&stdout);
    assert_eq!(results.len(), 4, "{stdout}");
    for name in ["04-b-wrong.wgsl", "06-b-wrong.wgsl"] {
        let path = folder.join(name);
        let (_, stdout, _) = check(&[path.to_str().unwrap(), "--json", "--out", &out_arg(&alone)]);
        let (_, by_itself) = &check_results(&stdout)[0];
        let (_, after_others) = results.iter().find(|(n, _)| n == name).unwrap();
        assert_eq!(by_itself, after_others, "{name}");
        assert_eq!(after_others["pass"], false, "{name}");
        let stem = name.trim_end_matches(".wgsl");
        let mut pngs = 0;
        for entry in std::fs::read_dir(alone.join(stem)).unwrap() {
            let png = entry.unwrap().file_name();
            let read = |out: &PathBuf| std::fs::read(out.join(stem).join(&png)).unwrap();
            assert!(read(&alone) == read(&together), "{name}: {png:?}");
            pngs += 1;
        }
        assert_eq!(pngs, 3 * after_others["cases"].as_array().unwrap().len());
    }
    let (_, lit) = results
        .iter()
        .find(|(n, _)| n == "04-b-wrong.wgsl")
        .unwrap();
    assert_eq!(lit["repair"]["verified"], true, "{lit}");
}

/// The product's own solutions pass all seven exercises in one process; the starters that
/// `exercise start` writes (and never overwrites) fail every one.
#[test]
fn reference_solutions_pass_and_the_untouched_starters_fail() {
    let (code, stdout, stderr) = check(&["tests/exercises", "--json"]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    let results = check_results(&stdout);
    assert_eq!(results.len(), 7, "{stdout}");
    for (name, result) in &results {
        assert_eq!(result["pass"], true, "{name}: {result}");
        assert!(result["cases"].as_array().unwrap().len() >= 6);
    }
    let dir = out_path("exercise-starters");
    let _ = std::fs::remove_dir_all(&dir);
    for number in 1..=7 {
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args(["exercise", "start", &number.to_string(), "--dir"])
            .arg(&dir)
            .args(["--lang", "en"])
            .output()
            .unwrap();
        assert!(output.status.success());
        let text = String::from_utf8_lossy(&output.stdout);
        assert!(
            text.contains("Wrote") && text.contains(&format!("{number}. ")),
            "{text}"
        );
    }
    let mine = dir.join("04-distance.wgsl");
    std::fs::write(&mine, "// mine\n").unwrap();
    let again = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args(["exercise", "start", "4", "--lang", "en", "--dir"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&again.stdout).contains("is there already"));
    assert_eq!(
        std::fs::read_to_string(&mine).unwrap(),
        "// mine\n",
        "never overwritten"
    );
    std::fs::copy("shaders/exercises/04-distance.wgsl", &mine).unwrap();
    let (code, stdout, _) = check(&[dir.to_str().unwrap(), "--json"]);
    assert_eq!(code, 1, "{stdout}");
    let results = check_results(&stdout);
    assert_eq!(results.len(), 7);
    assert!(results.iter().all(|(_, r)| r["pass"] == false), "{stdout}");
    let list = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
        .args(["exercise", "list", "--lang", "en", "--dir"])
        .arg(&dir)
        .output()
        .unwrap();
    let list = String::from_utf8_lossy(&list.stdout);
    assert_eq!(list.matches("not yet passed").count(), 7, "{list}");
}

/// What a student file in the tests says it must get, on its first line: `// expect: pass`,
/// or `// expect: fail CATEGORY` with the mistake's part of the formula.
fn expectation(path: &std::path::Path) -> Option<String> {
    let source = std::fs::read_to_string(path).unwrap();
    let first = source.lines().next().unwrap_or_default();
    let wanted = first
        .strip_prefix("// expect: ")
        .unwrap_or_else(|| panic!("{}", path.display()));
    match wanted.trim() {
        "pass" => None,
        fail => Some(fail.strip_prefix("fail ").unwrap().to_string()),
    }
}

/// Checks every file of `folder` and holds each to its expectation: a right file passes, a
/// wrong one fails. A wrong file's diagnosis names a cause only with a repair that was run
/// again on the GPU (`repair.verified`, its edits on the file's own lines); otherwise it says
/// what the probes measured (labs.md §13). Returns the (right, wrong, repaired) counts.
fn graded_as_expected(folder: &str) -> (usize, usize, usize) {
    let graded = graded_with_lines(folder);
    (graded.right, graded.wrong, graded.repaired)
}

/// What [`graded_with_lines`] counts.
struct Graded {
    right: usize,
    wrong: usize,
    repaired: usize,
    /// Repairs with an edit on the line the file says its mistake is on.
    on_stated_line: usize,
}

/// The line a wrong file says its mistake is on (`// mistake on line K: …`).
fn stated_line(path: &std::path::Path) -> Option<u64> {
    let source = std::fs::read_to_string(path).unwrap();
    let second = source.lines().nth(1)?;
    let rest = second.strip_prefix("// mistake on line ")?;
    rest.split(':').next()?.trim().parse().ok()
}

/// [`graded_as_expected`], counting also the repairs on the stated line of the mistake.
fn graded_with_lines(folder: &str) -> Graded {
    let (code, stdout, stderr) = check(&[folder, "--json", "--lang", "en"]);
    assert!(code == 0 || code == 1, "{code}: {stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    let results = check_results(&stdout);
    let files = std::fs::read_dir(folder).unwrap().filter(|e| {
        e.as_ref()
            .unwrap()
            .path()
            .extension()
            .is_some_and(|x| x == "wgsl")
    });
    assert_eq!(results.len(), files.count(), "{stdout}");
    let (mut right, mut wrong, mut repaired, mut on_stated_line) = (0, 0, 0, 0);
    for (name, result) in &results {
        let path = std::path::Path::new(folder).join(name);
        match expectation(&path) {
            None => {
                right += 1;
                assert_eq!(result["pass"], true, "{name} is right: {result}");
                assert!(result["repair"].is_null(), "{name}: {result}");
            }
            Some(category) => {
                wrong += 1;
                assert_eq!(
                    result["pass"], false,
                    "{name} is wrong ({category}): {result}"
                );
                let diagnosis = &result["diagnosis"];
                let id = diagnosis["id"].as_str().unwrap();
                if id == "repair" {
                    repaired += 1;
                    let repair = &result["repair"];
                    assert_eq!(repair["verified"], true, "{name}: {result}");
                    let edits = repair["edits"].as_array().unwrap();
                    if let Some(line) = stated_line(&path)
                        && edits.iter().any(|e| e["line"] == line)
                    {
                        on_stated_line += 1;
                    }
                    let lines = std::fs::read_to_string(&path).unwrap();
                    for edit in repair["edits"].as_array().unwrap() {
                        let line = edit["line"].as_u64().unwrap() as usize;
                        let text = lines.lines().nth(line - 1).unwrap();
                        let from = edit["from"].as_str().unwrap();
                        assert!(
                            text.contains(from.lines().next().unwrap()),
                            "{name}: {edit}"
                        );
                        let said = format!("Line {line}: ");
                        assert!(diagnosis["message"].as_str().unwrap().contains(&said));
                    }
                } else {
                    assert!(result["repair"].is_null(), "{name}: {result}");
                    let measured = [
                        "measured.",
                        "black",
                        "not_finite",
                        "images",
                        "term",
                        "per_pixel",
                    ];
                    assert!(
                        measured.iter().any(|m| id.starts_with(m)),
                        "{name}: {result}"
                    );
                }
            }
        }
    }
    Graded {
        right,
        wrong,
        repaired,
        on_stated_line,
    }
}

/// Students' files the grader was not written for (`tests/exercises/students/`, written by
/// people who never read it, every exercise, one mistake each in many styles): every right
/// file passes, every wrong one fails, and most are told the repair of their own line.
#[test]
fn student_files_are_told_what_the_probes_find() {
    let (right, wrong, repaired) = graded_as_expected("tests/exercises/students");
    assert_eq!((right, wrong), (17, 55));
    println!("students: {repaired} of {wrong} repaired");
    assert!(repaired >= STUDENTS_REPAIRED, "{repaired}");
}

/// The wrong files of each class the grader repairs, at the least: 40, 41 and 38 on lavapipe
/// when the search was written (BENCHMARKS.md), less two for another GPU's rounding.
const STUDENTS_REPAIRED: usize = 38;
const HELDOUT_1_REPAIRED: usize = 39;
const HELDOUT_2_REPAIRED: usize = 36;
/// Repaired, and repaired on the stated line, at the least: what lavapipe gives (BENCHMARKS.md),
/// less two for another GPU's rounding.
const HELDOUT_3_REPAIRED: (usize, usize) = (25, 23);
const HELDOUT_4_REPAIRED: (usize, usize) = (25, 24);
const HELDOUT_5_REPAIRED: (usize, usize) = (24, 24);
const HELDOUT_6_REPAIRED: (usize, usize) = (23, 20);
const HELDOUT_7_REPAIRED: (usize, usize) = (25, 23);
const HELDOUT_8_REPAIRED: (usize, usize) = (25, 25);

/// Two more classes, written by people who never read the grader, after it was designed
/// (`tests/exercises/heldout-1/` and `-2/`; their first runs are in BENCHMARKS.md).
#[test]
fn held_out_classes_are_told_what_the_probes_find() {
    let (right, wrong, repaired) = graded_as_expected("tests/exercises/heldout-1");
    assert_eq!((right, wrong), (17, 57));
    println!("heldout-1: {repaired} of {wrong} repaired");
    assert!(repaired >= HELDOUT_1_REPAIRED, "{repaired}");
    let (right, wrong, repaired) = graded_as_expected("tests/exercises/heldout-2");
    assert_eq!((right, wrong), (20, 54));
    println!("heldout-2: {repaired} of {wrong} repaired");
    assert!(repaired >= HELDOUT_2_REPAIRED, "{repaired}");
}

/// Classes written by helpers who never read the grader, after the repair search was written
/// (`tests/exercises/heldout-3/` to `-8/`, each wrong file naming its mistake's line; first
/// runs in BENCHMARKS.md): right files pass, wrong ones fail, and the repairs are on the
/// mistakes' own lines.
#[test]
fn classes_written_after_the_repair_search_are_repaired_on_their_own_lines() {
    for (folder, counts, at_least) in [
        ("tests/exercises/heldout-3", (9, 27), HELDOUT_3_REPAIRED),
        ("tests/exercises/heldout-4", (9, 27), HELDOUT_4_REPAIRED),
        ("tests/exercises/heldout-5", (9, 27), HELDOUT_5_REPAIRED),
        ("tests/exercises/heldout-6", (9, 27), HELDOUT_6_REPAIRED),
        ("tests/exercises/heldout-7", (9, 27), HELDOUT_7_REPAIRED),
        ("tests/exercises/heldout-8", (9, 27), HELDOUT_8_REPAIRED),
    ] {
        let graded = graded_with_lines(folder);
        assert_eq!((graded.right, graded.wrong), counts, "{folder}");
        let (repaired, on_line) = (graded.repaired, graded.on_stated_line);
        println!("{folder}: {repaired} repaired, {on_line} on the stated line");
        assert!(repaired >= at_least.0, "{folder}: {repaired}");
        assert!(on_line >= at_least.1, "{folder}: {on_line}");
    }
}

/// The usual mistakes, each the reference with one change, are told the repair of that line;
/// in Korean as in English, at each `--hint` level.
#[test]
fn the_usual_mistakes_are_named() {
    let (_, wrong, repaired) = graded_as_expected("tests/exercises/mistakes");
    // 05-per-pixel is said as such: no edit of a line mends it.
    assert_eq!((wrong, repaired), (28, 27));
    let file = "tests/exercises/mistakes/04-light-reversed.wgsl";
    let (_, stdout, _) = check(&[file, "--lang", "ko"]);
    assert!(
        stdout.contains("번째 줄: `fragment.position - light.position`의 방향이 반대입니다"),
        "{stdout}"
    );
    assert!(stdout.contains("| 경우 |"), "{stdout}");
    let told = |hint: &str| {
        let (code, stdout, _) = check(&[file, "--json", "--lang", "en", "--hint", hint]);
        assert_eq!(code, 1);
        check_results(&stdout).remove(0).1
    };
    let (term, line, fix) = (told("term"), told("line"), told("fix"));
    let message = |r: &serde_json::Value| r["diagnosis"]["message"].as_str().unwrap().to_string();
    assert!(message(&term).starts_with("In the diffuse term"), "{term}");
    assert!(!message(&term).contains("Line "), "{term}");
    assert!(term["repair"]["edits"].as_array().unwrap().is_empty());
    assert!(
        message(&line).contains("Line 7: `fragment.position - light.position`"),
        "{line}"
    );
    assert!(!message(&line).contains("becomes") && line["repair"]["edits"][0].get("to").is_none());
    assert!(
        message(&fix).contains("`let toLight = light.position - fragment.position;`"),
        "{fix}"
    );
    assert_eq!(
        fix["repair"]["edits"][0]["to"],
        "light.position - fragment.position"
    );
    // The repair as `--json` gives it, applied to the file: the file passes.
    let mut source = std::fs::read_to_string(file).unwrap();
    let edit = &fix["repair"]["edits"][0];
    let line = edit["line"].as_u64().unwrap() as usize;
    let start: usize = source.lines().take(line - 1).map(|l| l.len() + 1).sum();
    let column = edit["column"].as_u64().unwrap() as usize;
    let at = start
        + source[start..]
            .chars()
            .take(column - 1)
            .map(char::len_utf8)
            .sum::<usize>();
    let from = edit["from"].as_str().unwrap();
    assert!(source[at..].starts_with(from), "{edit}");
    source.replace_range(at..at + from.len(), edit["to"].as_str().unwrap());
    let dir = out_path("repaired");
    std::fs::create_dir_all(&dir).unwrap();
    let repaired = dir.join("04-distance.wgsl");
    std::fs::write(&repaired, source).unwrap();
    let (code, stdout, stderr) = check(&[repaired.to_str().unwrap()]);
    assert_eq!(code, 0, "{stdout}{stderr}");
}

/// A person's mistakes with the files get one line each and exit status 2, before any GPU
/// work and with nothing written.
#[test]
fn bad_exercise_files_get_one_line_and_exit_2() {
    let dir = out_path("bad-exercise-files");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("empty")).unwrap();
    let file = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        path.display().to_string()
    };
    let reference = std::fs::read_to_string("tests/exercises/04-distance.wgsl").unwrap();
    let syntax = file(
        "04-syntax.wgsl",
        reference
            .replace("let d = length", "let d = lenght(")
            .as_bytes(),
    );
    let wrong = file(
        "04-wrong.wgsl",
        reference.replace("fn shade(", "fn shading(").as_bytes(),
    );
    let huge = file("04-huge.wgsl", &vec![b' '; 10 * 1024 * 1024]);
    let binary = file("04-binary.wgsl", &[0x23, 0xff, 0xfe, 0x00]);
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    let line_of = |needle: &str| reference.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let cases: Vec<(Vec<String>, String)> = vec![
        (
            vec![syntax.clone()],
            format!("{syntax}:{}:", line_of("let d = length")),
        ),
        (vec![wrong], "defines no `fn shade(".into()),
        (vec![huge], "at most 1048576 bytes".into()),
        (vec![binary], "not UTF-8".into()),
        (
            vec![dir.join("04-missing.wgsl").display().to_string()],
            "no such file".into(),
        ),
        (
            vec![dir.join("empty").display().to_string()],
            "no exercise files in it".into(),
        ),
        (
            vec![
                "tests/exercises/04-distance.wgsl".into(),
                "--exercise".into(),
                "9".into(),
            ],
            "--exercise".into(),
        ),
    ];
    for (args, expected) in cases {
        let mut all: Vec<&str> = args.iter().map(String::as_str).collect();
        all.extend(["--out", out]);
        let (code, stdout, stderr) = check(&all);
        assert_eq!(code, 2, "{args:?}: {stdout}{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(&expected), "{args:?}: {stderr}");
        assert!(stdout.is_empty(), "{args:?}: {stdout}");
        assert!(!std::path::Path::new(out).exists(), "{args:?} wrote {out}");
    }
}

/// A shader that never finishes, in the middle of a batch, is stopped at the time limit (counted
/// from its own start, not the worker's) and is that file's failure; the files before and after
/// it are checked.
#[test]
fn a_shader_that_never_finishes_is_stopped_and_the_next_file_checked() {
    let dir = out_path("endless-shader");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let reference = std::fs::read_to_string("tests/exercises/04-distance.wgsl").unwrap();
    let endless = reference.replace(
        "    return (ambient",
        "    var x = 0.0;\n    for (var i = 0u; i < 1000000000u; i++) { x += sin(f32(i)); }\n    return vec3(x * 1e-30) + (ambient",
    );
    std::fs::write(dir.join("04-b-endless.wgsl"), endless).unwrap();
    std::fs::write(dir.join("04-a-right.wgsl"), &reference).unwrap();
    std::fs::write(dir.join("04-c-right.wgsl"), &reference).unwrap();
    let start = std::time::Instant::now();
    let (code, stdout, stderr) = check(&[dir.to_str().unwrap(), "--timeout", "8", "--json"]);
    assert_eq!(code, 1, "{stdout}{stderr}");
    let results = check_results(&stdout);
    assert_eq!(results.len(), 3, "{stdout}");
    assert_eq!(results[0].1["pass"], true, "{stdout}");
    assert_eq!(results[1].0, "04-b-endless.wgsl");
    assert_eq!(results[1].1["timed_out"], true, "{stdout}");
    assert_eq!(results[2].1["pass"], true, "{stdout}");
    assert!(stderr.is_empty(), "{stderr}");
    assert!(start.elapsed().as_secs() < 60, "{:?}", start.elapsed());
}

/// The tokens of a WGSL source: identifiers and numbers, operators, and the text between.
fn wgsl_tokens(source: &str) -> Vec<String> {
    let mut tokens: Vec<String> = Vec::new();
    let mut chars = source.chars().peekable();
    while let Some(c) = chars.next() {
        let mut token = c.to_string();
        let word = |c: char| c.is_alphanumeric() || c == '_' || c == '.';
        if word(c) {
            while let Some(&n) = chars.peek().filter(|n| word(**n)) {
                token.push(n);
                chars.next();
            }
        } else if c.is_whitespace() {
            while let Some(&n) = chars.peek().filter(|n| n.is_whitespace()) {
                token.push(n);
                chars.next();
            }
        }
        tokens.push(token);
    }
    tokens
}

/// A one-token mutation of `source`, chosen by `random`: a token deleted or doubled, an
/// operator or an identifier swapped for another of the file's, a number changed, or two lines
/// swapped.
fn mutant(source: &str, random: &mut phong_lab::seeded::SeededRandom) -> String {
    let mut tokens = wgsl_tokens(source);
    let pick = |random: &mut phong_lab::seeded::SeededRandom, n: usize| {
        (random.next_u64() % n as u64) as usize
    };
    let solid: Vec<usize> = (0..tokens.len())
        .filter(|i| !tokens[*i].trim().is_empty())
        .collect();
    let at = solid[pick(random, solid.len())];
    match pick(random, 6) {
        0 => tokens[at].clear(),
        1 => tokens[at] = tokens[at].repeat(2),
        2 => {
            const OPERATORS: [&str; 6] = ["+", "-", "*", "/", "<", ">"];
            tokens[at] = OPERATORS[pick(random, OPERATORS.len())].to_string();
        }
        3 => {
            let words: Vec<String> = tokens
                .iter()
                .filter(|t| t.chars().next().is_some_and(char::is_alphabetic))
                .cloned()
                .collect();
            tokens[at] = words[pick(random, words.len())].clone();
        }
        4 => {
            let numbers = ["0.0", "1.0", "2.0", "-1.0", "0.5", "1e30", "0"];
            tokens[at] = numbers[pick(random, numbers.len())].to_string();
        }
        _ => {
            let mut lines: Vec<&str> = source.lines().collect();
            let (a, b) = (pick(random, lines.len()), pick(random, lines.len()));
            lines.swap(a, b);
            return lines.join("\n") + "\n";
        }
    }
    tokens.concat()
}

/// Seeded one-token mutations of the reference solutions each end cleanly: a pass, a fail, or
/// one line and exit 2 — never a crash, an ERROR line or a run past the time limit.
/// `PHONG_LAB_MUTANTS=200` makes it the bench (`benches/mutants.sh`), which prints the counts.
#[test]
fn mutants_of_the_solutions_each_end_cleanly() {
    let count: usize = std::env::var("PHONG_LAB_MUTANTS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(14);
    let dir = out_path("mutants");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let solutions: Vec<PathBuf> = (1..=7)
        .map(|n| {
            std::fs::read_dir("tests/exercises")
                .unwrap()
                .map(|e| e.unwrap().path())
                .find(|p| {
                    p.file_name()
                        .unwrap()
                        .to_string_lossy()
                        .starts_with(&format!("0{n}-"))
                })
                .unwrap()
        })
        .collect();
    let mut random = phong_lab::seeded::SeededRandom::new(2026);
    for i in 0..count {
        let solution = &solutions[i % solutions.len()];
        let source = std::fs::read_to_string(solution).unwrap();
        let name = solution.file_name().unwrap().to_string_lossy().to_string();
        let (number, rest) = name.split_once('-').unwrap();
        std::fs::write(
            dir.join(format!("{number}-m{i:03}-{rest}")),
            mutant(&source, &mut random),
        )
        .unwrap();
    }
    let started = std::time::Instant::now();
    let (code, stdout, stderr) = check(&[dir.to_str().unwrap(), "--json", "--timeout", "20"]);
    let seconds = started.elapsed().as_secs_f64();
    assert!((0..=2).contains(&code), "{code}: {stderr}");
    assert!(
        !stderr.contains("ERROR") && !stderr.contains("panicked"),
        "{stderr}"
    );
    let results = check_results(&stdout);
    assert_eq!(results.len(), count, "{stdout}");
    let (mut pass, mut fail, mut refused) = (0, 0, 0);
    for (name, result) in &results {
        assert_ne!(result["timed_out"], true, "{name}");
        if let Some(error) = result["error"].as_str() {
            refused += 1;
            assert_eq!(error.lines().count(), 1, "{name}: {error}");
            assert!(stderr.contains(error), "{name}: {error} is not on stderr");
        } else if result["pass"] == true {
            pass += 1;
        } else {
            fail += 1;
            assert!(
                result["diagnosis"]["message"].is_string(),
                "{name}: {result}"
            );
        }
    }
    assert_eq!(stderr.lines().count(), refused, "{stderr}");
    println!(
        "mutants: {count}, pass {pass}, fail {fail}, one line and exit 2: {refused}, {seconds:.1} s"
    );
}

/// Files that are valid WGSL alone and would break only in the GPU pipeline — the inputs
/// declared as bindings or globals as in GLSL, an entry point of their own, a pipeline
/// constant, a derivative in the vertex stage — get one line at the student's line and exit
/// 2, before any pipeline; a formula that gives NaN is told so. No ERROR line, and quickly.
#[test]
fn hostile_files_get_one_line_and_no_gpu_errors() {
    let dir = out_path("hostile-files");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let reference = std::fs::read_to_string("tests/exercises/04-distance.wgsl").unwrap();
    let gouraud = std::fs::read_to_string("tests/exercises/05-gouraud.wgsl").unwrap();
    let import = "#import phong_lab::exercise::{Fragment, Light, Material, texel}\n";
    let after_import = |extra: &str| reference.replacen(import, &format!("{import}{extra}\n"), 1);
    let import_line = reference
        .lines()
        .position(|l| l.starts_with("#import"))
        .unwrap()
        + 2;
    let files: Vec<(&str, String, &str)> = vec![
        (
            "04-uniform.wgsl",
            after_import("@group(2) @binding(9) var<uniform> lightPos: vec3<f32>;"),
            "light.position",
        ),
        (
            "04-binding-zero.wgsl",
            after_import("@group(0) @binding(0) var<uniform> viewPos: vec3<f32>;"),
            "fragment.view_position",
        ),
        (
            "04-storage.wgsl",
            after_import("@group(1) @binding(0) var<storage, read> lights: array<vec4<f32>>;"),
            "a global or a binding",
        ),
        (
            "04-private.wgsl",
            after_import("var<private> counter: f32;"),
            "a global or a binding",
        ),
        (
            "04-entry-point.wgsl",
            after_import("@fragment fn fragment() -> @location(0) vec4<f32> { return vec4(1.0); }"),
            "entry point",
        ),
        (
            "04-override.wgsl",
            after_import("override strength: f32 = 1.0;"),
            "pipeline constant",
        ),
        (
            "05-derivative.wgsl",
            gouraud.replace(
                "return ",
                "let slope = dpdx(vertex.position.x);\n    return slope * 0.0 + ",
            ),
            "05-derivative.wgsl:",
        ),
    ];
    for (name, source, _) in &files {
        std::fs::write(dir.join(name), source).unwrap();
    }
    let started = std::time::Instant::now();
    for (name, _, expected) in &files {
        let path = dir.join(name);
        let (code, stdout, stderr) = check(&[path.to_str().unwrap()]);
        assert_eq!(code, 2, "{name}: {stdout}{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{name}: {stderr}");
        assert!(stderr.contains(expected), "{name}: {stderr}");
        assert!(!stderr.contains("ERROR"), "{name}: {stderr}");
        if name.starts_with("04-") {
            let at = format!("{}:{import_line}:", path.display());
            assert!(stderr.starts_with(&at), "{name}: {stderr}");
        }
    }
    // 0 / 0 at run time, as a length that is 0 divides.
    let nan = reference.replace(
        "    return (ambient",
        "    let zero = length(fragment.normal * 0.0);\n    return vec3(zero / zero) + (ambient",
    );
    std::fs::write(dir.join("04-nan.wgsl"), nan).unwrap();
    let (code, stdout, stderr) = check(&[dir.join("04-nan.wgsl").to_str().unwrap(), "--json"]);
    assert_eq!(code, 1, "{stdout}{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    let result = &check_results(&stdout)[0].1;
    let message = result["diagnosis"]["message"].as_str().unwrap();
    // Said as a measurement, or as the verified repair of the line that divides by 0.
    let repaired = result["repair"]["edits"][0]["from"] == "zero / zero";
    assert!(message.contains("not a number") || repaired, "{message}");
    let seconds = started.elapsed().as_secs_f64();
    assert!(seconds < 10.0 * files.len() as f64, "{seconds} s");
}

/// The share of pixels within 2/255 of each other in every channel, and the largest difference.
fn image_closeness(a: &image::RgbImage, b: &image::RgbImage) -> (f64, u8) {
    assert_eq!(a.dimensions(), b.dimensions());
    let differences: Vec<u8> = a
        .pixels()
        .zip(b.pixels())
        .map(|(p, q)| (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap())
        .collect();
    let within = differences.iter().filter(|d| **d <= 2).count();
    let worst = differences.iter().copied().max().unwrap_or(0);
    (within as f64 / differences.len() as f64, worst)
}

fn exercise_file(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/exercises");
    path.join(name).display().to_string()
}

/// `--formula FILE` (labs 20–22): the reference solution of exercise 4 draws the probe in the
/// course's bytes and the labs' scenes within the parity bar; exercise 5's draws the crane side
/// by side as the course's Gouraud does, exercise 6's the texture lab; a wrong file differs.
#[test]
fn a_students_formula_lights_the_scenes_as_the_courses_does() {
    let formula = |file: &str| vec!["--formula".to_string(), exercise_file(file)];
    let right = formula("04-distance.wgsl");
    let wrong = formula("mistakes/04-diffuse-twice.wgsl");
    let course = render("formula-probe-course", &[], SIZE, SIZE);
    let yours = render("formula-probe-yours", &right, SIZE, SIZE);
    assert!(course == yours, "the probe differs from the course's bytes");
    let cases: [(&str, Vec<String>, Vec<String>); 5] = [
        ("solar", right.clone(), vec![]),
        ("crane", right.clone(), vec![]),
        ("snow", right.clone(), vec![]),
        (
            "crane",
            formula("05-gouraud.wgsl"),
            vec!["--compare".into()],
        ),
        ("texture", formula("06-texture.wgsl"), vec![]),
    ];
    for (index, (scene, file, extra)) in cases.iter().enumerate() {
        let width = 240;
        let name = format!("formula-{scene}-{index}");
        let course = render_scene(scene, &format!("{name}-course"), extra, width, 135);
        let args: Vec<String> = file.iter().chain(extra).cloned().collect();
        let yours = render_scene(scene, &format!("{name}-yours"), &args, width, 135);
        let (within, worst) = image_closeness(&course, &yours);
        assert!(
            within >= 0.995 && worst <= 16,
            "{name}: {within:.4} within 2/255, worst {worst}"
        );
        if index < 3 {
            let args: Vec<String> = wrong.iter().chain(extra).cloned().collect();
            let mistaken = render_scene(scene, &format!("{name}-wrong"), &args, width, 135);
            let (within, _) = image_closeness(&course, &mistaken);
            assert!(
                within < 0.99,
                "{name}: a wrong formula drew the course's image"
            );
        }
    }
}

/// `--state` says which formula draws and which lights the course's formula lights (the
/// crane's headlamp is a spot, which exercise 4 does not cover); `F6` switches to the course's.
#[test]
fn the_state_reports_the_formula_in_use() {
    let state_of = |keys: &str| {
        let state = out_path("formula-state").with_extension("json");
        let args = [
            "--formula".to_string(),
            exercise_file("04-distance.wgsl"),
            "--keys".into(),
            keys.into(),
            "--state".into(),
            state.display().to_string(),
        ];
        render_scene("crane", "formula-state", &args, 64, 36);
        let text = std::fs::read_to_string(&state).unwrap();
        serde_json::from_str::<serde_json::Value>(&text).unwrap()["formula"].clone()
    };
    let yours = state_of("wait=1");
    assert_eq!(yours["in_use"], "student", "{yours}");
    assert!(
        yours["file"]
            .as_str()
            .unwrap()
            .ends_with("04-distance.wgsl")
    );
    assert_eq!(yours["course_lit"], serde_json::json!(["spot"]), "{yours}");
    let course = state_of("F6");
    assert_eq!(course["in_use"], "course", "{course}");
    // Tab keeps it through the scenes: the snow scene has point lights only.
    let after_tab = state_of("Tab");
    assert_eq!(after_tab["in_use"], "student", "{after_tab}");
    assert_eq!(
        after_tab["course_lit"],
        serde_json::json!([]),
        "{after_tab}"
    );
}

/// A `--formula` file that is not there, is not named for an exercise or does not compile is
/// one line and exit status 2, and nothing is written.
#[test]
fn a_bad_formula_file_is_one_line_and_exit_2() {
    let folder = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bad-formulas");
    std::fs::create_dir_all(&folder).unwrap();
    let broken = folder.join("04-broken.wgsl");
    let text = "fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n  return vec3(1.0)\n}\n";
    std::fs::write(&broken, text).unwrap();
    let unnamed = folder.join("my-formula.wgsl");
    std::fs::copy(exercise_file("04-distance.wgsl"), &unnamed).unwrap();
    let missing = folder.join("04-missing.wgsl");
    for (file, says) in [
        (&broken, "04-broken.wgsl:3:"),
        (&unnamed, "NN-name.wgsl"),
        (&missing, "no such file"),
    ] {
        let out = folder.join("never.png");
        let output = Command::new(env!("CARGO_BIN_EXE_phong-lab"))
            .args([
                "render", "--scene", "solar", "--width", "64", "--height", "36",
            ])
            .arg("--out")
            .arg(&out)
            .arg("--formula")
            .arg(file)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(says), "{stderr}");
        assert!(!out.exists(), "{} was written", out.display());
    }
}

/// Gradescope's `run_autograder` on a submission of a right file, a wrong one, one that does
/// not compile and one that never ends: `results.json` has a test per exercise of the points
/// file, with Gradescope's fields; the failing ones score 0 and say why; `score` is the sum.
#[test]
fn run_autograder_writes_gradescopes_results_for_a_submission() {
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gradescope-root");
    let _ = std::fs::remove_dir_all(&root);
    let submission = root.join("submission/exercises");
    std::fs::create_dir_all(&submission).unwrap();
    std::fs::create_dir_all(root.join("source")).unwrap();
    std::fs::write(
        root.join("source/points.txt"),
        "1=10\n2=10\n3=15\n4=20\n5=5\n",
    )
    .unwrap();
    let exercises = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/exercises");
    std::fs::copy(
        exercises.join("01-ambient.wgsl"),
        submission.join("01-ambient.wgsl"),
    )
    .unwrap();
    let not_compiling = "fn shade(fragment: Fragment, light: Light, material: Material) -> vec3<f32> {\n    return light.colour;\n}\n";
    std::fs::write(submission.join("02-diffuse.wgsl"), not_compiling).unwrap();
    let endless = std::fs::read_to_string(exercises.join("03-specular.wgsl"))
        .unwrap()
        .replacen(
            "    return ",
            "    var x = 0.0;\n    for (var i = 0u; i < 1000000000u; i++) { x += sin(f32(i)); }\n    return vec3(x * 1e-30) + ",
            1,
        );
    std::fs::write(submission.join("03-specular.wgsl"), endless).unwrap();
    let wrong = exercises.join("mistakes/04-light-reversed.wgsl");
    std::fs::copy(wrong, submission.join("04-distance.wgsl")).unwrap();
    let script =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("grading/gradescope/run_autograder");
    let output = Command::new("bash")
        .arg(script)
        .env("AUTOGRADER_ROOT", &root)
        .env("PHONG_LAB", env!("CARGO_BIN_EXE_phong-lab"))
        .env("PHONG_LAB_TIMEOUT", "8")
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = std::fs::read_to_string(root.join("results/results.json")).unwrap();
    let results: serde_json::Value = serde_json::from_str(&text).unwrap();
    let tests = results["tests"].as_array().unwrap();
    assert_eq!(tests.len(), 5, "{results}");
    let field = |index: usize, name: &str| tests[index][name].clone();
    let scores: Vec<f64> = tests.iter().map(|t| t["score"].as_f64().unwrap()).collect();
    assert_eq!(scores, [10.0, 0.0, 0.0, 0.0, 0.0], "{results}");
    assert_eq!(
        results["score"].as_f64(),
        Some(scores.iter().sum()),
        "{results}"
    );
    assert!(results["execution_time"].is_u64() && results["output"].is_string());
    for test in tests {
        assert!(
            test["name"].is_string() && test["output"].is_string(),
            "{test}"
        );
        assert!(
            test["max_score"].is_number() && test["visibility"].is_string(),
            "{test}"
        );
        let status = test["status"].as_str().unwrap();
        assert!(status == "passed" || status == "failed", "{test}");
    }
    assert_eq!(field(0, "status"), "passed");
    let says = |index: usize, words: &str| {
        let output = field(index, "output");
        assert!(
            output.as_str().unwrap().contains(words),
            "test {index}: {output}"
        );
    };
    says(1, "02-diffuse.wgsl:2:");
    says(2, "timed out after 8 s");
    says(3, "points the wrong way round");
    says(4, "05-gouraud.wgsl");
}

/// At render scale 0.5 each pixel is the formula's value at a pixel of the half-size picture:
/// the scaled render is the half-size render at scale 1, each pixel spread over 2 × 2 (nearest,
/// byte for byte), for the probe and for a lab scene side by side.
#[test]
fn a_scaled_render_is_the_smaller_render_spread_nearest() {
    let scaled = vec!["--render-scale".to_string(), "0.5".into()];
    for (scene, extra, (width, height)) in [
        ("probe", vec![], (160, 160)),
        ("crane", vec!["--compare".to_string()], (480, 180)),
    ] {
        let small = render_scene(
            scene,
            &format!("scale-{scene}-small"),
            &extra,
            width / 2,
            height / 2,
        );
        let args: Vec<String> = extra.iter().chain(&scaled).cloned().collect();
        let large = render_scene(scene, &format!("scale-{scene}-large"), &args, width, height);
        let differing = large
            .enumerate_pixels()
            .filter(|(x, y, pixel)| **pixel != *small.get_pixel(x / 2, y / 2))
            .count();
        assert_eq!(
            differing, 0,
            "{scene}: pixels unlike the half-size render's"
        );
    }
}

/// `phong-lab report` with `args`: (status, stdout, stderr).
fn report(args: &[&str]) -> (i32, String, String) {
    phong_lab("report", args)
}

/// A class of eight made from the test sets: right, wrong, broken and missing files, an empty
/// folder, and two files the same once renamed. Returns the class's folder.
fn small_class(root: &std::path::Path) -> PathBuf {
    let class = root.join("class");
    let _ = std::fs::remove_dir_all(&class);
    let put = |student: &str, name: &str, source: &str| {
        let folder = class.join(student);
        std::fs::create_dir_all(&folder).unwrap();
        std::fs::write(folder.join(name), source).unwrap();
    };
    let read = |path: &str| std::fs::read_to_string(format!("tests/exercises/{path}")).unwrap();
    let right_2 = read("02-diffuse.wgsl");
    put("alice", "02-diffuse.wgsl", &right_2);
    put(
        "alice",
        "04-distance.wgsl",
        &read("mistakes/04-no-distance.wgsl"),
    );
    put(
        "bob",
        "02-diffuse.wgsl",
        &read("mistakes/02-unwanted-distance.wgsl"),
    );
    put("bob", "04-distance.wgsl", &read("04-distance.wgsl"));
    put("chaewon", "02-mine.wgsl", "fn shade( {\n");
    put(
        "chaewon",
        "04-mine.wgsl",
        &read("mistakes/04-light-reversed.wgsl"),
    );
    // The same as alice's once renamed, comments and spaces aside.
    let renamed = right_2
        .replace("normalVector", "n")
        .replace("lightDir", "l");
    put("dohyun", "02-copy.wgsl", &format!("// mine\n{renamed}"));
    put(
        "eunji",
        "04-distance.wgsl",
        &read("mistakes/04-inverse-square.wgsl"),
    );
    put(
        "junho",
        "02-diffuse.wgsl",
        &read("mistakes/02-unwanted-distance.wgsl"),
    );
    put(
        "junho",
        "04-distance.wgsl",
        &read("mistakes/04-light-reversed.wgsl"),
    );
    put("minji", "notes.txt", "nothing handed in");
    std::fs::create_dir_all(class.join("seoyeon")).unwrap();
    class
}

/// The finding `check --json`'s line is counted under: its verified repair's part and first
/// edit's kind, else its diagnosis's id (a file that is not checked: `error`).
fn finding_of(line: &serde_json::Value) -> String {
    if line.get("error").is_some_and(|e| !e.is_null()) {
        return "error".into();
    }
    let diagnosis = &line["diagnosis"];
    match line["repair"]["edits"][0]["kind"].as_str() {
        Some(kind) => {
            let part = diagnosis["findings"][0]["tags"][0].as_str().unwrap();
            format!("repair.{part}.{kind}")
        }
        None => diagnosis["id"].as_str().unwrap_or("images").into(),
    }
}

/// The class report (issue 38): its grades and findings are what `check --json` says of the
/// same files, it reads back from its own `grades.jsonl`, bad input is one line and writes
/// nothing, and headless Chromium draws the page: a row per student and the SVG charts.
#[test]
fn a_class_report_says_what_check_says_and_opens_in_a_browser() {
    let root =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("report-{}", std::process::id()));
    std::fs::create_dir_all(&root).unwrap();
    let class = small_class(&root);
    let out = root.join("report");
    let (code, _, stderr) = report(&[
        class.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--points",
        "2=5,4=10",
        "--lang",
        "en",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        !stderr.to_lowercase().contains("error") && !stderr.contains("WARN"),
        "{stderr}"
    );
    // `check --json` of the same files, one run.
    let files: Vec<String> = ["alice", "bob", "chaewon", "dohyun", "eunji", "junho"]
        .iter()
        .flat_map(|s| std::fs::read_dir(class.join(s)).unwrap())
        .map(|e| e.unwrap().path().display().to_string())
        .collect();
    let args: Vec<&str> = files
        .iter()
        .map(String::as_str)
        .chain(["--json", "--lang", "en"])
        .collect();
    let (_, stdout, _) = check(&args);
    let lines: Vec<serde_json::Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), files.len(), "{stdout}");
    let student_of = |file: &str| {
        std::path::Path::new(file)
            .parent()
            .unwrap()
            .file_name()
            .unwrap()
            .to_string_lossy()
            .to_string()
    };
    let exercise_of = |file: &str| {
        std::path::Path::new(file)
            .file_name()
            .unwrap()
            .to_string_lossy()[..2]
            .parse::<u32>()
            .unwrap()
    };
    // grades.csv: every student × exercise, each checked file as check says.
    let grades = std::fs::read_to_string(out.join("grades.csv")).unwrap();
    let rows = phong_lab::exercise::class::csv::parse(&grades);
    assert_eq!(
        rows[0],
        [
            "student", "exercise", "outcome", "pass", "points", "finding"
        ]
    );
    assert_eq!(rows.len(), 1 + 8 * 2, "{grades}");
    for line in &lines {
        let file = line["file"].as_str().unwrap();
        let (student, number) = (student_of(file), exercise_of(file).to_string());
        let row = rows
            .iter()
            .find(|r| r[0] == student && r[1] == number)
            .unwrap();
        let pass = line["pass"].as_bool().unwrap();
        assert_eq!(row[3], pass.to_string(), "{file}: {row:?}");
        let points = if pass {
            if number == "2" { "5" } else { "10" }
        } else {
            "0"
        };
        assert_eq!(row[4], points, "{row:?}");
        if !pass {
            assert_eq!(row[5], finding_of(line), "{file}: {line}");
        }
    }
    for student in ["minji", "seoyeon"] {
        let theirs: Vec<_> = rows.iter().filter(|r| r[0] == student).collect();
        assert!(theirs.iter().all(|r| r[2] == "missing"), "{theirs:?}");
    }
    // findings.csv: each finding's count is the number of students check gave it.
    let findings = phong_lab::exercise::class::csv::parse(
        &std::fs::read_to_string(out.join("findings.csv")).unwrap(),
    );
    for row in &findings[1..] {
        let (number, id, count) = (&row[0], &row[1], row[2].parse::<usize>().unwrap());
        let from_check = (lines.iter())
            .filter(|l| exercise_of(l["file"].as_str().unwrap()).to_string() == *number)
            .filter(|l| !l["pass"].as_bool().unwrap() && finding_of(l) == *id)
            .count();
        let missing = (rows.iter())
            .filter(|r| r[1] == *number && r[2] == "missing")
            .count();
        let expected = if id == "missing" { missing } else { from_check };
        assert_eq!(count, expected, "{row:?}");
    }
    // The mistake two students made is counted once, with both.
    let twice = |number: &str| {
        findings
            .iter()
            .any(|r| r[0] == number && r[1] != "missing" && r[2] == "2")
    };
    assert!(twice("2") && twice("4"), "{findings:?}");
    // The page says the same, and names the two files that are the same once renamed.
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    for row in &findings[1..] {
        assert!(
            index.contains(&format!(
                "data-finding=\"{}\" data-count=\"{}\"",
                row[1], row[2]
            )),
            "{row:?}"
        );
    }
    let same = index
        .split("class=\"same\"")
        .nth(1)
        .expect("a list of the same files");
    let groups: Vec<&str> = same.split("<li>").skip(1).collect();
    // alice and dohyun (renamed), and the two pairs who handed in the same mistake's file.
    assert_eq!(groups.len(), 3, "{same}");
    assert!(
        groups[0].contains("alice") && groups[0].contains("dohyun"),
        "{same}"
    );
    assert!(
        out.join("students/alice.html").is_file()
            && out.join("thumbs").read_dir().unwrap().count() > 0
    );
    // Read back from its own grades.jsonl: the same tables.
    let again = root.join("again");
    let from = out.join("grades.jsonl");
    let (code, _, stderr) = report(&[
        class.to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
        "--points",
        "2=5,4=10",
        "--from",
        from.to_str().unwrap(),
    ]);
    assert_eq!((code, stderr.as_str()), (0, ""));
    assert_eq!(
        std::fs::read_to_string(again.join("grades.csv")).unwrap(),
        grades
    );
    // Bad input: one line, exit 2, nothing written.
    let bad = root.join("bad.jsonl");
    std::fs::write(
        &bad,
        format!(
            "{}\nnot json\n",
            std::fs::read_to_string(&from)
                .unwrap()
                .lines()
                .next()
                .unwrap()
        ),
    )
    .unwrap();
    let nowhere = root.join("nowhere");
    let (code, _, stderr) = report(&[
        class.to_str().unwrap(),
        "--out",
        nowhere.to_str().unwrap(),
        "--from",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.starts_with("error: ")
            && stderr.contains("bad.jsonl:2:")
            && stderr.lines().count() == 1,
        "{stderr}"
    );
    assert!(!nowhere.exists());
    let staging = |root: &std::path::Path| {
        let names = std::fs::read_dir(root)
            .unwrap()
            .map(|e| e.unwrap().file_name());
        names
            .filter(|n| n.to_string_lossy().contains(".writing-"))
            .count()
    };
    assert_eq!(staging(&root), 0, "a half-written report is left behind");
    let (code, _, stderr) = report(&[
        root.join("class/seoyeon").to_str().unwrap(),
        "--out",
        nowhere.to_str().unwrap(),
    ]);
    assert_eq!((code, stderr.lines().count()), (2, 1), "{stderr}");
    assert!(!nowhere.exists());
    // In a real browser: the rendered DOM has a row per student and the charts, and the
    // screenshot is not blank.
    let chromium = |args: &[&str]| {
        Command::new("chromium")
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--hide-scrollbars",
            ])
            .args(args)
            .output()
            .expect("Chromium runs (apt-get install chromium; .ci/run installs it)")
    };
    let url = format!(
        "file://{}",
        out.join("index.html").canonicalize().unwrap().display()
    );
    let dom = String::from_utf8_lossy(&chromium(&["--dump-dom", &url]).stdout).into_owned();
    assert_eq!(dom.matches("<tr class=\"student\">").count(), 8, "{dom}");
    assert!(dom.matches("<svg class=\"chart\"").count() >= 3, "{dom}");
    let shot = root.join("report.png");
    let screenshot = format!("--screenshot={}", shot.display());
    chromium(&[&screenshot, "--window-size=1200,1600", &url]);
    let image = image::open(&shot).expect("a screenshot").to_rgb8();
    let first = *image.get_pixel(0, 0);
    let differing = image.pixels().filter(|p| **p != first).count();
    assert!(differing > image.pixels().len() / 50, "the page is blank");
    let _ = std::fs::remove_dir_all(root);
}

/// The frames of an APNG, decoded as RGB.
fn apng_frames(path: &std::path::Path) -> Vec<image::RgbImage> {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let frames = reader.info().animation_control.expect("an APNG").num_frames;
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    (0..frames)
        .map(|_| {
            let info = reader.next_frame(&mut buffer).unwrap();
            image::RgbImage::from_raw(
                info.width,
                info.height,
                buffer[..info.buffer_size()].to_vec(),
            )
            .unwrap()
        })
        .collect()
}

/// A play with a held key, the panel's edits and a drive of the crane: replayed twice it
/// writes the same state and the same animation to the byte; frame k of the APNG is the image
/// `render` writes of the play cut at frame k; the GIF has the same frames, 256 colours each.
#[test]
fn a_play_replays_the_same_every_time_and_animates_frame_for_frame() {
    let folder = out_path("play").with_extension("");
    std::fs::create_dir_all(&folder).unwrap();
    let play = folder.join("crane.keys");
    let steps = "hold=x:40\nedit=kd:0.2@lower_body down=b wait=20";
    std::fs::write(
        &play,
        format!("# a test play\nscene=crane\n{steps}\nedit=mode:gouraud wait=20\n"),
    )
    .unwrap();
    let run = |name: &str, keys: &str, extra: &[&str]| {
        let file = |ext: &str| folder.join(format!("{name}.{ext}"));
        let (code, _, stderr) = phong_lab(
            "render",
            &[
                &format!("--keys={keys}"),
                "--width=96",
                "--height=54",
                &format!("--state={}", file("json").display()),
            ]
            .into_iter()
            .chain(extra.iter().copied())
            .collect::<Vec<_>>(),
        );
        assert!(code == 0 && stderr.is_empty(), "{name}: {stderr}");
        file("json")
    };
    let every = ["--every=20"];
    let animate = |name: &str, ext: &str| {
        let path = folder.join(format!("{name}.{ext}"));
        let animation = format!("--animation={}", path.display());
        let state = run(
            name,
            &format!("@{}", play.display()),
            &[&animation, every[0]],
        );
        (
            std::fs::read(&path).unwrap(),
            std::fs::read(state).unwrap(),
            path,
        )
    };
    let (first, first_state, path) = animate("first", "png");
    let (second, second_state, _) = animate("second", "png");
    assert!(first == second, "the same play, another animation");
    assert_eq!(
        String::from_utf8(first_state.clone()).unwrap(),
        String::from_utf8(second_state).unwrap()
    );
    let state: serde_json::Value = serde_json::from_slice(&first_state).unwrap();
    assert_eq!(state["frame"], 80);
    assert_eq!(state["lighting"]["shading"], "gouraud");
    assert_eq!(state["crane"]["moving"]["lower_body"], "+");

    let frames = apng_frames(&path);
    assert_eq!(frames.len(), 4, "frames 20, 40, 60 and 80");
    assert!(frames.iter().all(|f| f.dimensions() == (96, 54)));
    assert_ne!(frames[0], frames[3], "the crane moved");
    // The play cut at frames 20 and 60, rendered as one still each.
    for (k, cut) in [
        (20, "down=x wait=20".to_string()),
        (60, steps.replace('\n', " ")),
    ] {
        let out = folder.join(format!("cut-{k}.png"));
        run(
            &format!("cut-{k}"),
            &cut,
            &["--scene=crane", &format!("--out={}", out.display())],
        );
        let still = image::open(&out).unwrap().into_rgb8();
        assert!(
            still == frames[k / 20 - 1],
            "frame {k} of the animation is not the still of the play cut there"
        );
    }

    // The lab's hand-in: the same play lit by a student's file, in one command.
    let hand_in = folder.join("hand-in.png");
    let formula = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/exercises/04-distance.wgsl"
    );
    let state = run(
        "hand-in",
        &format!("@{}", play.display()),
        &[
            &format!("--animation={}", hand_in.display()),
            "--every=20",
            &format!("--formula={formula}"),
        ],
    );
    let state: serde_json::Value = serde_json::from_slice(&std::fs::read(state).unwrap()).unwrap();
    assert_eq!(state["formula"]["in_use"], "student", "{state}");
    assert_eq!(apng_frames(&hand_in).len(), 4);

    let (gif, _, gif_path) = animate("gif", "gif");
    assert!(gif.starts_with(b"GIF89a"));
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(gif)).unwrap();
    let gif_frames = image::AnimationDecoder::into_frames(decoder)
        .collect_frames()
        .unwrap();
    assert_eq!(gif_frames.len(), 4, "{}", gif_path.display());
    for (gif, exact) in gif_frames.iter().zip(&frames) {
        assert_eq!(gif.buffer().dimensions(), exact.dimensions());
    }
    let _ = std::fs::remove_dir_all(folder);
}

/// A play's mistakes are one line that says where, exit status 2, and nothing is written.
#[test]
fn a_bad_play_is_one_line_with_its_place_and_exit_status_2() {
    let folder = out_path("bad-plays").with_extension("");
    std::fs::create_dir_all(&folder).unwrap();
    let out = folder.join("never.png");
    for (name, text, says) in [
        (
            "unknown-key",
            "wait=3 Hyper\n",
            "unknown-key.keys:1:8: unknown key 'Hyper'",
        ),
        (
            "hold",
            "c\nhold=Up\n",
            "hold.keys:2:1: 'hold=Up': hold=KEY:FRAMES",
        ),
        (
            "edit",
            "edit=kd:x\n",
            "edit.keys:1:1: edit=kd:x: 'x' is not a number",
        ),
        (
            "edit-field",
            "wait=1 edit=glow:1\n",
            "edit-field.keys:1:8: edit=glow:1: unknown edit 'glow'",
        ),
        (
            "scene",
            "# recorded\nscene=moon\nwait=3\n",
            "scene.keys:2: scene=moon: unknown scene 'moon'; the scenes are",
        ),
        (
            "long",
            "wait=216000 c\n",
            "the script runs 216001 frames; at most 216000",
        ),
    ] {
        let play = folder.join(format!("{name}.keys"));
        std::fs::write(&play, text).unwrap();
        let keys = format!("--keys=@{}", play.display());
        let (code, stdout, stderr) = phong_lab(
            "render",
            &[
                "--width=8",
                "--height=8",
                &format!("--out={}", out.display()),
                &keys,
            ],
        );
        assert_eq!(code, 2, "{name}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{name}: {stderr}");
        assert!(stderr.contains(says), "{name}: {stderr}");
        assert!(stdout.is_empty() && !out.exists(), "{name}");
    }
    for (args, says) in [
        (vec!["--keys=wait=3", "--animation=a.bmp"], "--animation"),
        (vec!["--animation=a.png"], "--keys"),
        (vec!["--keys=c", "--animation=a.png", "--fps=0"], "--fps"),
        (
            vec!["--keys=edit=reset", "--animation=a.png"],
            "--animation",
        ),
        (vec!["--keys=wait=3"], "--out"),
    ] {
        let (code, _, stderr) = phong_lab(
            "render",
            &[&["--width=8", "--height=8"], &args[..]].concat(),
        );
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
    assert!(!std::path::Path::new("a.png").exists());
    let _ = std::fs::remove_dir_all(folder);
}
