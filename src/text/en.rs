//! English: every text the window shows, by id. `ko.rs` has the same ids in the same order.

/// `(id, text)`; `{0}`, `{1}`… are filled in where the text is shown.
pub(super) const TEXTS: &[(&str, &str)] = &[
    // The keys every scene shares.
    ("key.quit", "quit"),
    ("key.next_scene", "next scene"),
    ("key.help", "show / hide this help"),
    ("key.panel", "control panel (window)"),
    ("key.shading", "shading: flat / Gouraud / Phong (cycles)"),
    (
        "key.specular_model",
        "specular: Phong (V·R) ↔ Blinn-Phong (N·H)",
    ),
    (
        "key.compare",
        "flat, Gouraud and Phong side by side ↔ one view",
    ),
    (
        "key.formula",
        "your formula (--formula FILE) ↔ the course's",
    ),
    (
        "key.render_scale",
        "render scale: auto / 1 / 0.75 / 0.5 / 0.375 / 0.25 (window, cycles)",
    ),
    ("key.screenshot", "save a screenshot (window)"),
    // The help overlay and `phong-lab keys`.
    ("help.title", "Keys (F1)"),
    ("help.held_repeats", "{0} (held: repeats)"),
    ("help.key", "key"),
    ("help.action", "action"),
    ("help.every_scene", "Every scene"),
    ("help.no_keys", "No keys of its own."),
    // The light keys most scenes share.
    ("light.colour", "light colour: next / previous"),
    ("light.on_off", "light on / off (ambient only when off)"),
    ("light.stop", "stop the light's revolution"),
    // The light's state lines.
    ("status.light_colour", "light colour"),
    ("status.light", "light"),
    ("status.light_motion", "light motion"),
    ("value.on", "on"),
    ("value.off_ambient_only", "off (ambient only)"),
    ("value.revolving_sign", "revolving {0}"),
    ("value.revolving", "revolving"),
    ("value.still", "still"),
    ("colour.white", "white"),
    ("colour.yellow", "yellow"),
    ("colour.cyan", "cyan"),
    ("colour.magenta", "magenta"),
    ("colour.custom", "custom"),
    // Solar (labs 15 + 20).
    ("solar.title", "Sun, planets and moons (labs 15 + 20)"),
    (
        "solar.light_revolve",
        "light revolves about the sun's y axis + / − (again: stop)",
    ),
    ("solar.projection", "orthographic / perspective projection"),
    ("solar.models", "solid / wireframe"),
    (
        "solar.rotate_all",
        "rotate everything about the sun's y axis + / −",
    ),
    (
        "solar.rotate_orbits",
        "rotate planets, moons and orbits about z + / −",
    ),
    ("solar.move_z", "move everything forward / back (z)"),
    ("solar.move_y", "move everything up / down"),
    ("solar.move_x", "move everything left / right"),
    ("solar.animation", "planets and moons revolve / stand still"),
    (
        "solar.textures",
        "textures on / off (the earth: Natural Earth's map)",
    ),
    ("status.planets_and_moons", "planets and moons"),
    ("status.projection", "projection"),
    ("value.orthographic", "orthographic"),
    ("value.perspective", "perspective"),
    ("status.models", "models"),
    ("value.solid", "solid"),
    ("value.wireframe", "wireframe"),
    // Crane (labs 17 + 21).
    ("crane.title", "The crane (labs 17 + 21)"),
    (
        "crane.light_revolve",
        "light revolves about the centre's y axis + / − (again: stop)",
    ),
    ("crane.stop", "stop every motion (light, crane, camera)"),
    (
        "crane.lower_body",
        "lower body moves along x + / − (again: stop)",
    ),
    (
        "crane.middle_body",
        "middle body turns about y + / − (again: stop)",
    ),
    (
        "crane.arms",
        "arms swing about z, opposite ways, ±90° (again: stop)",
    ),
    ("crane.camera_z", "camera moves along z + / −"),
    ("crane.camera_x", "camera moves along x + / −"),
    (
        "crane.camera_turn",
        "camera turns about its own y axis + / −",
    ),
    (
        "crane.camera_orbit",
        "camera orbits the centre's y axis + / − (again: stop)",
    ),
    (
        "crane.headlamp",
        "headlamp on / off (a spotlight on the middle body)",
    ),
    ("status.headlamp", "headlamp"),
    ("crane.reset", "reset every motion and the camera"),
    ("status.lower_body", "lower body"),
    ("status.middle_body", "middle body"),
    ("status.arms", "arms"),
    ("status.camera_orbit", "camera orbit"),
    // Snow (lab 22).
    ("snow.title", "Snow (lab 22)"),
    (
        "snow.light_revolve",
        "light revolves about the z axis + / − (again: stop)",
    ),
    (
        "snow.light_distance",
        "light nearer / farther (its circle's radius − / + 0.5, 2…15)",
    ),
    ("snow.intensity", "light intensity + / − 1 (0…20)"),
    ("snow.toggle_snow", "the snow falls / stops"),
    (
        "snow.camera_orbit",
        "camera orbits the y axis + / − (again: stop)",
    ),
    (
        "snow.reset",
        "everything back to the start (light, snow, orbits, camera)",
    ),
    ("status.light_orbit", "light orbit"),
    ("value.light_orbit", "radius {0}, at {1}°"),
    ("status.light_intensity", "light intensity"),
    ("status.snow", "snow"),
    ("value.falling", "falling"),
    // The texture lab (labs 23 + 25).
    ("texture.title", "The texture lab (labs 23 + 25)"),
    ("texture.shape", "cube ↔ pyramid"),
    (
        "texture.turn_x",
        "turn about the x axis + / − (again: stop)",
    ),
    (
        "texture.turn_y",
        "turn about the y axis + / − (again: stop)",
    ),
    ("texture.stop", "stop turning"),
    (
        "texture.texture",
        "texture on / off (off: C is the colour alone)",
    ),
    ("texture.lighting", "lighting on / off (off: pixel = C)"),
    (
        "texture.filter",
        "filter: next / previous (nearest, linear, mipmap, in turn)",
    ),
    ("texture.background", "background image on / off (lab 25)"),
    ("texture.camera", "camera nearer / farther (2.5…30)"),
    ("texture.reset", "everything back to the start"),
    ("status.shape", "shape"),
    ("value.cube", "cube"),
    ("value.pyramid", "pyramid"),
    ("status.turning", "turning"),
    ("value.turning", "about {0} {1}"),
    ("status.texture", "texture"),
    ("status.lighting", "lighting"),
    ("value.off", "off"),
    ("status.filter", "filter"),
    ("value.nearest", "nearest"),
    ("value.linear", "linear"),
    ("value.mipmap", "mipmap"),
    ("status.background", "background"),
    ("status.camera_distance", "camera distance"),
    // Winter (lab 24).
    ("winter.title", "Winter (lab 24)"),
    ("winter.camera_height", "camera down / up by 0.1 (0.5…10)"),
    (
        "winter.camera_turn",
        "camera turns 10° about the y axis + / −",
    ),
    (
        "winter.light_turn",
        "directional light turns 15° about the y axis + / −",
    ),
    ("status.light_direction", "light direction"),
    ("status.camera", "camera"),
    ("value.camera_height_turn", "height {0}, turned {1}°"),
    // Probe.
    ("probe.title", "Probe: one sphere, one light"),
    // The names of the objects a click selects (see `Texts::object_name`).
    ("object.sun", "sun"),
    ("object.planet", "planet"),
    ("object.moon", "moon"),
    ("object.floor", "floor"),
    ("object.lower_body", "lower body"),
    ("object.middle_body", "middle body"),
    ("object.left_arm", "left arm"),
    ("object.right_arm", "right arm"),
    ("object.centre", "centre"),
    ("object.red", "red"),
    ("object.green", "green"),
    ("object.blue", "blue"),
    ("object.flake", "flake"),
    ("object.probe_sphere", "probe sphere"),
    ("object.cube_face", "cube face"),
    ("object.pyramid_face", "pyramid face"),
    ("object.light", "light"),
    ("object.headlamp", "headlamp"),
    ("object.background", "background"),
    ("object.ground", "ground"),
    ("object.snowman_base", "snowman base"),
    ("object.snowman_middle", "snowman middle"),
    ("object.snowman_head", "snowman head"),
    ("object.eye", "eye"),
    ("object.button", "button"),
    ("object.nose", "nose"),
    ("object.ice_cube", "ice cube"),
    // The control panel (F2).
    ("compare.flat", "flat shading"),
    ("compare.gouraud", "Gouraud shading"),
    ("compare.phong", "Phong shading"),
    ("curves.title", "The formula's curves"),
    ("curves.inspected", "inspected point"),
    ("panel.title", "Lighting lab (F2)"),
    ("panel.material", "Material"),
    ("panel.all_objects", "all objects"),
    ("panel.click_an_object", "click an object"),
    ("panel.selected", "selected: {0}"),
    ("panel.shininess", "shininess n"),
    ("panel.light", "Light"),
    ("panel.light_on", "on (off: ambient only)"),
    ("panel.intensity", "intensity"),
    ("panel.attenuation", "attenuation"),
    ("panel.no_attenuation", "none"),
    ("panel.inverse_distance", "1/d"),
    ("panel.quadratic", "quadratic"),
    ("panel.light_kind", "kind"),
    ("panel.point_light", "point"),
    ("panel.directional_light", "directional"),
    ("panel.spot_light", "spot"),
    ("panel.direction", "direction D"),
    ("panel.cone", "cone inner / outer"),
    ("panel.formula", "Formula"),
    ("panel.shading", "shading"),
    ("panel.specular_model", "specular"),
    ("panel.phong_specular", "Phong (V·R)"),
    ("panel.blinn_phong_specular", "Blinn-Phong (N·H)"),
    ("panel.texture", "texture"),
    ("panel.own_image", "its own (or the checker)"),
    ("panel.checker", "checker"),
    ("panel.earth", "earth"),
    ("panel.reset", "Reset"),
    ("panel.screenshot", "Screenshot (F12): {0}"),
    ("panel.frame_time", "frame {0} ms ({1} fps)"),
    ("panel.frame_time_measuring", "frame time: measuring…"),
    ("shading.flat", "flat"),
    ("shading.gouraud", "Gouraud"),
    ("shading.phong", "Phong"),
    ("term.ambient", "ambient"),
    ("term.diffuse", "diffuse"),
    ("term.specular", "specular"),
    ("formula.term_off", "[{0}: off]"),
    ("formula.cone", "cone"),
    ("formula.pixel", "pixel"),
    // The formula inspector (a click on an object).
    (
        "inspector.no_distance",
        "none: a directional light has no d",
    ),
    ("inspector.cone", "spot cone factor"),
    ("inspector.title", "Formula inspector"),
    ("inspector.point", "point {0}  ·  pixel ({1}, {2})"),
    (
        "inspector.legend",
        "N white · L yellow · V cyan · R magenta",
    ),
    ("inspector.formula_8bit", "formula, 8-bit"),
    ("inspector.gpu_pixel", "GPU pixel"),
    ("inspector.difference", "GPU − {0}"),
    ("inspector.mode_value", "{0} computes"),
    ("inspector.mode_loss", "{0} − Phong, 8-bit"),
    ("inspector.reading", "reading…"),
    ("inspector.mip_level", "mip level"),
    ("inspector.texel", "texel ({0}, {1}), level {2}"),
    ("inspector.texture_color", "C = texel × colour"),
    (
        "inspector.not_phong",
        "The rows above are the formula at this point, per pixel (Phong shading). {0} computes it elsewhere: flat once per triangle, at its first vertex with the face's normal; Gouraud at the vertices, blending the colours. \"{0} − Phong\" is what the mode loses here.",
    ),
    // Shader trouble while hot reload watches the files.
    ("shader.title", "Shader error"),
    (
        "shader.rejected",
        "The shader edit does not compile; the last good version is in use:",
    ),
    (
        "shader.deleted",
        "A shader file was deleted; the version loaded before stays in use:",
    ),
    (
        "shader.failing",
        "A shader failed to compile; the objects that use it are not drawn:",
    ),
    ("exercise.1.title", "Ambient light"),
    ("exercise.2.title", "Diffuse light"),
    ("exercise.3.title", "Specular light"),
    ("exercise.4.title", "The distance factor 1/d"),
    (
        "exercise.5.title",
        "Gouraud shading: the formula per vertex",
    ),
    (
        "exercise.6.title",
        "Texture: C is the texel times the colour",
    ),
    ("exercise.7.title", "A spotlight"),
    (
        "exercise.1.lesson",
        "Compute the ambient term and the object's colour: pixel = Ka·Ia × C.\nThe handout's lines:\n    vec3 ambient = ambientLight * lightColor;\n    vec3 result = ambient * objectColor;\nIn the contract: Ka is material.ka, Ia is light.ambient, C is material.color. \
Return the colour; the app clamps it to 0…1. No light direction is needed yet.",
    ),
    (
        "exercise.2.lesson",
        "Add the diffuse term: (Ka·Ia + Kd·max(N·L, 0)·Ip) × C, with no 1/d (as the handout's listing).\nThe handout's lines:\n    vec3 normalVector = normalize(Normal);\n    vec3 lightDir = normalize(lightPos - FragPos);\n    float diffuseLight = max(dot(norm, lightDir), 0.0);\n    vec3 diffuse = diffuseLight * lightColor;\n    vec3 result = (ambient + diffuse) * objectColor;\n\
N is fragment.normal, interpolated and not unit length: normalize it. L points from the surface to the light: normalize(light.position − fragment.position). Ip is light.color, Kd is material.kd. Everything is in world space.",
    ),
    (
        "exercise.3.lesson",
        "Add the specular term: (Ka·Ia + Kd·max(N·L, 0)·Ip + Ks·max(V·R, 0)^n·Ip) × C, still with no 1/d.\nThe handout's lines:\n    vec3 viewDir = normalize(viewPos - FragPos);\n    vec3 reflectDir = reflect(-lightDir, normVector);\n    float specularLight = max(dot(viewDir, reflectDir), 0.0);\n    specularLight = pow(specularLight, shininess);\n    vec3 specular = specularLight * lightColor;\n\
V points from the surface to the camera: normalize(fragment.view_position − fragment.position). R = reflect(−L, N): WGSL's reflect(e, n) reflects the incoming e, so pass −L. n is material.shininess, Ks is material.ks. The lecture's V·R, not Blinn's N·H.",
    ),
    (
        "exercise.4.lesson",
        "The whole formula of the lecture: I = Ka·Ia + (Ip / d)·(Kd·max(N·L, 0) + Ks·max(V·R, 0)^n), pixel = I × C.\nd is the distance from the surface to the light, length(light.position − fragment.position); it divides the diffuse and the specular terms, not the ambient one. 1/d, not 1/d².",
    ),
    (
        "exercise.5.lesson",
        "Gouraud shading: write exercise 4's formula as fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32>. The app calls it at each vertex (vertex.position, vertex.normal of that vertex) in the vertex stage and interpolates the colours across the triangle, \
as the handout's Gouraud shader computes the light in the vertex shader. Compare the coarse sphere's highlight with Phong shading: it follows the triangles.",
    ),
    (
        "exercise.6.lesson",
        "Exercise 4 with a texture: C = texel(fragment.uv) × material.color, then I × C as before. texel(uv) reads the bound image with the case's filter (nearest or linear); its bytes are the formula's C as they are, no gamma.",
    ),
    (
        "exercise.7.lesson",
        "Exercise 4 for a spotlight: the diffuse and specular terms are multiplied by the cone factor, the ambient term is not.\ncos θ = dot(−L, light.direction) (D, the spot's axis, unit length; L from the surface to the light),\nfactor = clamp((cos θ − light.cos_outer) / (light.cos_inner − light.cos_outer), 0, 1):\n\
1 inside the inner angle, 0 beyond the outer one, a linear step between.",
    ),
    ("exercise.list.heading", "The exercises"),
    ("exercise.list.no_file", "no file yet"),
    ("exercise.list.passed", "passed"),
    ("exercise.list.failed", "not yet passed"),
    ("exercise.list.unchecked", "not checked yet"),
    (
        "exercise.start.written",
        "Wrote {0}. Edit it, then: phong-lab check {0}",
    ),
    (
        "exercise.start.kept",
        "{0} is there already; it is kept as it is.",
    ),
    ("check.case", "case"),
    ("check.within", "within 2/255"),
    ("check.worst", "worst"),
    ("check.pass", "pass"),
    ("check.yes", "yes"),
    ("check.no", "no"),
    (
        "check.passed",
        "{0}: exercise {1} passes ({2} of {2} cases).",
    ),
    (
        "check.failed",
        "{0}: exercise {1} does not pass yet ({2} of {3} cases).",
    ),
    (
        "check.timed_out",
        "{0}: timed out after {1} s: the shader did not finish (a loop that never ends?).",
    ),
    (
        "check.unknown_difference",
        "The image differs in a way no known mistake and no single term explains; look at the difference images (--out DIR).",
    ),
    ("check.gpu_refused", "{0}: the GPU refused the shader: {1}"),
    ("check.term_missing", "The {0} term is missing."),
    (
        "check.term_scaled",
        "The {0} term is about {1}× what it should be.",
    ),
    ("term.name.ambient", "ambient"),
    ("term.name.diffuse", "diffuse"),
    ("term.name.specular", "specular"),
    (
        "probe.no_coefficient",
        "The {0} term is not multiplied by {1}: with every coefficient at 0 it is still there.",
    ),
    (
        "probe.not_zero",
        "With Ka, Kd and Ks all 0 the answer is {0}, not black: every term is multiplied by its coefficient.",
    ),
    (
        "probe.swapped_coefficient",
        "The {0} term is multiplied by {1} where {2} is due.",
    ),
    (
        "probe.ks_in_power",
        "Ks is inside the power: halving Ks takes the specular term to 0.5^n of itself; it is Ks × pow(max(V·R, 0), n).",
    ),
    (
        "probe.direction",
        "The highlight is brightest with the camera at {0}° from the normal, where the mirror direction R is at {1}° (on the far side from the light): R = reflect(−L, N) = 2(N·L)N − L, V = normalize(fragment.view_position − fragment.position).",
    ),
    (
        "probe.too_narrow",
        "The highlight is only where V is exactly the mirror direction R: its exponent is far above material.shininess; pow(max(V·R, 0.0), material.shininess).",
    ),
    (
        "probe.cone_inverted",
        "The spot is dark along its axis and lights where it does not point: cos θ = dot(−L, light.direction) (L from the surface to the light), factor = clamp((cos θ − light.cos_outer) / (light.cos_inner − light.cos_outer), 0.0, 1.0), 1 inside the inner angle.",
    ),
    (
        "probe.camera_in_term",
        "The {0} term changes when the camera moves back along its line of sight, and it has no camera in it: L and d are from the surface to the light, light.position − fragment.position.",
    ),
    (
        "probe.texture_channels",
        "The texel's channels are read as .{0}: C = texel(fragment.uv) × material.color, red with red.",
    ),
    (
        "probe.cone_specular",
        "The specular term is not in the spot's cone: it is lit beyond the outer angle; the cone factor multiplies the diffuse and the specular term.",
    ),
    (
        "probe.two_sided",
        "The diffuse term lights the side away from the light as well: max(dot(N, L), 0.0), not abs() (the back side gets no light).",
    ),
    (
        "probe.direction_normal",
        "The highlight is brightest with the camera along the normal, where the mirror direction R is 35° off it: the term follows N·V or N·(L + V), not V·R with R = reflect(−L, N) (a half vector must be normalized, and the lecture's term is V·R).",
    ),
    (
        "probe.dark_at_distance",
        "The {0} term is dark with the light at distance 2 and lit at distance 1: its distance factor is wrong; Ip / d with d = length(light.position − fragment.position), a float.",
    ),
    (
        "probe.color_added",
        "With Ka, Kd and Ks all 0 the answer is C: the colour is added; the pixel is I × C (material.color multiplies the light).",
    ),
    ("probe.also", "Also:"),
    (
        "probe.black",
        "Your function returns black for every input: write the formula (phong-lab exercise start {0} prints the lesson).",
    ),
    (
        "probe.not_finite",
        "Your function returns a value that is not a number (NaN or ∞) on the probes {0}: usually normalize() of a zero vector, a division by zero, or pow() of a negative number.",
    ),
    ("probe.missing", "The {0} term is missing: it is {1}."),
    (
        "probe.unwanted",
        "There is a {0} term, which exercise {1} does not have yet: leave it out.",
    ),
    (
        "probe.value",
        "The {0} term alone is {1} where the formula gives {2}: it is {3}.",
    ),
    (
        "probe.follows_missing",
        "The {0} term does not change with {1}: it is {2}.",
    ),
    (
        "probe.follows_extra",
        "The {0} term changes with {1}, which is not in it: it is {2}.",
    ),
    (
        "probe.follows_scaled",
        "When {1} is halved, the {0} term keeps ×{3} where the formula keeps ×{4}: it is {2}.",
    ),
    (
        "probe.ia_ip_ambient",
        "The ambient term uses Ip (light.color) where Ia (light.ambient) is due: it is Ka·Ia = material.ka × light.ambient.",
    ),
    (
        "probe.ia_ip_light",
        "The {0} term uses Ia (light.ambient) where Ip (light.color) is due.",
    ),
    (
        "probe.distance",
        "The {0} term falls off as d^{1} where the formula's goes as d^{2}: {3}.",
    ),
    (
        "probe.hint.no_distance",
        "divide it by d once, Ip / d with d = length(light.position − fragment.position)",
    ),
    (
        "probe.hint.unwanted_distance",
        "this exercise has no 1/d yet (the handout's listing)",
    ),
    (
        "probe.hint.square",
        "that is 1/d²; the lecture's formula divides by d once",
    ),
    (
        "probe.hint.distance",
        "d is length(light.position − fragment.position), the distance from the surface to the light",
    ),
    (
        "probe.light_not_normalized",
        "L is not normalized: the diffuse term goes as d^{0} with the light's distance where the formula's goes as d^{1}; L = normalize(light.position − fragment.position).",
    ),
    (
        "probe.normal",
        "The answer changes when fragment.normal is longer: normalize(fragment.normal) (the interpolated normal is not unit length).",
    ),
    (
        "probe.view_length",
        "The {0} term changes when the camera moves back along its line of sight: V is a direction, normalize(fragment.view_position − fragment.position).",
    ),
    (
        "probe.origin",
        "The {0} term changes when the point, the light and the camera all move together: a direction is measured from the world origin; L = light.position − fragment.position, V = fragment.view_position − fragment.position.",
    ),
    (
        "probe.point_light",
        "The {0} term changes with light.direction or the cone (light.cos_inner, light.cos_outer), which a point light does not use.",
    ),
    (
        "probe.cosine",
        "The diffuse term does not follow N·L as the light moves round the point (×{0} where the formula's cos 60° / cos 35° gives ×{1}): N·L = dot(normalize(fragment.normal), normalize(light.position − fragment.position)).",
    ),
    (
        "probe.diffuse_negative",
        "The diffuse term is negative (or not a number) where the light is behind the surface: max(dot(N, L), 0.0).",
    ),
    (
        "probe.back_lit",
        "The side away from the light is lit and the side facing it is dark: L points from the light to the surface; L = normalize(light.position − fragment.position).",
    ),
    (
        "probe.peak",
        "Where V is the mirror direction R, the specular term is {0} where the formula gives {1} (its peak, Ks·Ip).",
    ),
    (
        "probe.shininess",
        "The highlight falls off as (V·R)^{0} where n = {1} (and as ^{2} where n = {3}): the exponent is material.shininess.",
    ),
    (
        "probe.shininess_fixed",
        "The highlight does not narrow with material.shininess (its exponent measures {0} for n = {1} and {2} for n = {3}): pow(max(V·R, 0.0), material.shininess).",
    ),
    (
        "probe.specular_negative",
        "The specular term is negative or not a number where V·R < 0: pow(max(dot(V, R), 0.0), n).",
    ),
    (
        "probe.wrong_side",
        "The highlight is on the wrong side (it shows where V·R < 0 and is dark where V = R): R = reflect(−L, N) (reflect takes the incoming direction) and V = normalize(fragment.view_position − fragment.position).",
    ),
    (
        "probe.blinn",
        "This is Blinn's (N·H)^n: the lecture's specular term is max(V·R, 0)^n with R = reflect(−L, N).",
    ),
    (
        "probe.cone_inside",
        "Inside the inner angle the light is {0} of what it is on the spot's axis: the cone factor is 1 all through the inner angle, clamp((cos θ − cos_outer) / (cos_inner − cos_outer), 0.0, 1.0).",
    ),
    (
        "probe.cone_outside",
        "Beyond the outer angle the light is {0} of what it is on the spot's axis: none is left there (the cone factor is 0, clamped).",
    ),
    (
        "probe.cone_between",
        "Between the inner and the outer angle the light is {0} of what it is on the spot's axis where the formula's cone factor is {1}: (cos θ − cos_outer) / (cos_inner − cos_outer), cos θ = dot(−L, light.direction).",
    ),
    (
        "probe.cone_missing",
        "The light does not stop at the spot's cone: multiply the diffuse and specular terms by clamp((cos θ − light.cos_outer) / (light.cos_inner − light.cos_outer), 0.0, 1.0), cos θ = dot(−L, light.direction).",
    ),
    (
        "probe.ambient_cone",
        "The ambient term changes with the spot's cone: only the diffuse and specular terms are in it.",
    ),
    (
        "probe.texture_missing",
        "The {0} term is not multiplied by texel(fragment.uv): C = texel(fragment.uv) × material.color multiplies the whole I.",
    ),
    (
        "probe.texture_where",
        "The texture is read at {0}: read it at fragment.uv.",
    ),
    (
        "probe.texture_value",
        "The {0} term with the texture is {1} where the formula gives {2}: C = texel(fragment.uv) × material.color.",
    ),
    (
        "probe.images",
        "Every probe of your function agrees with the formula, but the case '{0}' differs: look at its difference image (--out DIR).",
    ),
    (
        "probe.per_pixel",
        "The formula is evaluated per pixel (fn shade): exercise 5 computes it per vertex, in fn vertex_color.",
    ),
    (
        "probe.formula.ambient",
        "Ka·Ia (material.ka × light.ambient), times C",
    ),
    (
        "probe.formula.diffuse",
        "Kd·max(N·L, 0)·Ip{0}{1} (material.kd, light.color), times C",
    ),
    (
        "probe.formula.specular",
        "Ks·max(V·R, 0)^n·Ip{0}{1} (material.ks, material.shininess, light.color), times C",
    ),
    ("probe.input.ka", "Ka (material.ka)"),
    ("probe.input.kd", "Kd (material.kd)"),
    ("probe.input.ks", "Ks (material.ks)"),
    ("probe.input.ia", "Ia (light.ambient)"),
    ("probe.input.ip", "Ip (light.color)"),
    (
        "probe.input.color",
        "the red channel of C (material.color.r)",
    ),
    (
        "exercise.key.sphere",
        "fine / coarse sphere (64 × 32 / 16 × 8)",
    ),
    (
        "exercise.light_revolve",
        "light revolves about the sphere's y axis + / − (again: stop)",
    ),
    ("exercise.view.yours", "yours"),
    ("exercise.view.expected", "expected"),
    ("exercise.view.difference", "difference × 32"),
    ("exercise.panel.checking", "checking the cases…"),
    ("exercise.panel.lesson", "The lesson"),
    ("exercise.panel.verdict", "The grader"),
    (
        "exercise.panel.compile_error",
        "Your file does not compile; the last good version is drawn:",
    ),
    (
        "exercise.scene_title",
        "Exercise mode — `phong-lab exercise N [FILE]`",
    ),
    (
        "exercise.key.orbit",
        "camera orbits the sphere's y axis + / − (again: stop)",
    ),
    (
        "exercise.panel.view_passes",
        "This view (as it was at the save): right ({0} % within 2/255).",
    ),
    (
        "exercise.panel.view_fails",
        "This view (as it was at the save): not right ({0} % within 2/255).",
    ),
    // A student's formula in the scenes (`--formula FILE`).
    ("formula.title", "Your formula (F6)"),
    (
        "formula.yours",
        "Lit by your formula: {0} (F6: the course's)",
    ),
    ("formula.course", "Lit by the course's formula (F6: yours)"),
    (
        "formula.course_lit",
        "{0} lights: the course's formula (exercise {1} does not cover them)",
    ),
    (
        "formula.error_kept",
        "Your file does not compile; the last good version is drawn:",
    ),
    (
        "formula.gone",
        "{0} is not there; the last good version is drawn.",
    ),
    // Gradescope's results.json (`check --format gradescope`).
    (
        "gradescope.missing",
        "No file for this exercise in the submission ({0}).",
    ),
    ("gradescope.summary", "{0} of {1} exercises pass."),
    // The render scale (`--render-scale`, F7).
    ("render_scale.status", "render scale"),
    ("render_scale.auto", "{0} (auto)"),
    (
        "inspector.scaled",
        "Drawn at render scale {0}: the pixel under the cursor is one of the smaller picture's (F7 to 1 for every pixel).",
    ),
    ("part.ambient", "In the ambient term Ka·Ia:"),
    ("part.diffuse", "In the diffuse term Kd·max(N·L, 0)·Ip:"),
    ("part.specular", "In the specular term Ks·max(V·R, 0)^n·Ip:"),
    ("part.distance", "In the distance factor:"),
    ("part.cone", "In the spot's cone factor:"),
    ("part.texture", "In the texel (C = texel(uv) ⊙ colour):"),
    ("part.formula", "In the formula:"),
    ("repair.part", "{0}"),
    ("repair.line", "Line {0}: {1}."),
    ("repair.becomes", "With the repair, line {0} reads {1}."),
    ("repair.field", "{0} is read where {1} is due"),
    ("repair.local", "{0} is used where {1} is due"),
    (
        "repair.sign_needed",
        "{0} needs a minus sign: it points the other way",
    ),
    (
        "repair.sign_extra",
        "the minus sign of {0} does not belong: it points the other way",
    ),
    ("repair.reversed", "{0} points the wrong way round"),
    ("repair.normalize_added", "{0} is not normalized"),
    (
        "repair.normalize_removed",
        "the normalize() of {0} does not belong: its length is needed",
    ),
    (
        "repair.max_added",
        "{0} is not kept at 0 or above: the formula has max(…, 0.0)",
    ),
    ("repair.call_removed", "the {1}(…) of {0} does not belong"),
    (
        "repair.factor_removed",
        "{0} has a factor that does not belong: {1}",
    ),
    ("repair.factor_added", "{0} lacks the factor {1}"),
    ("repair.divisor_added", "{0} is not divided by {1}"),
    (
        "repair.squared",
        "{0} divides once where the formula divides by the square: {1}",
    ),
    (
        "repair.unsquared",
        "{0} is a square where the formula has {1}",
    ),
    (
        "repair.arguments",
        "the arguments of {1} in {0} are the wrong way round",
    ),
    (
        "repair.number",
        "{0} is a fixed number where the formula has {1}",
    ),
    (
        "repair.point",
        "{0} is a point where a direction is due: {1}",
    ),
    ("repair.term_added", "{0} leaves out {1}"),
    (
        "measure.zero",
        "With Ka = Kd = Ks = 0 your function gives {0}; the formula gives {1}.",
    ),
    (
        "measure.texture",
        "With the texture, the {0} term at uv = {1} is {2}; the formula's is {3}.",
    ),
    ("measure.cone.inside", "Inside the inner angle"),
    ("measure.cone.outside", "Outside the outer angle"),
    (
        "measure.cone.away",
        "With the spot turned away from the point",
    ),
    (
        "measure.cone.between",
        "Between the inner and the outer angle",
    ),
    (
        "measure.cone",
        "{0}, the diffuse term is ×{1} of its value on the spot's axis; the formula's is ×{2}.",
    ),
    (
        "measure.cone_specular",
        "Outside the spot's cone the specular term is {0}; the formula's is {1}.",
    ),
    (
        "measure.present",
        "The {0} term alone is black; the formula's is {1} ({2}).",
    ),
    (
        "measure.absent",
        "Your function has a {0} term, {1}, where exercise {2} has none.",
    ),
    (
        "measure.value",
        "The {0} term alone is {1}; the formula's is {2} ({3}).",
    ),
    (
        "measure.follows",
        "With {1} halved, the {0} term becomes ×{2}; the formula's becomes ×{3}.",
    ),
    (
        "measure.distance",
        "With the light moved twice as far along the same ray, the {0} term goes as d^{1}; the formula's as d^{2}.",
    ),
    (
        "measure.normal_length",
        "With Fragment.normal 2.5 times as long, the {0} term becomes ×{1}; the formula's ×{2}.",
    ),
    (
        "measure.camera_distance",
        "With the camera twice as far along the same ray, the {0} term becomes ×{1}; the formula's ×{2}.",
    ),
    (
        "measure.moved",
        "With the point, the light and the camera all moved by (4, −3, 5), the {0} term becomes ×{1}; the formula's ×{2}.",
    ),
    (
        "measure.spot_inputs",
        "With light.direction and the cone changed for this point light, the {0} term becomes ×{1}; the formula's ×{2}.",
    ),
    (
        "measure.ambient_cone",
        "Outside the spot's cone the ambient term becomes ×{0}; the formula's ×{1}.",
    ),
    (
        "measure.cosine",
        "With the light moved round the point from 35° to 60° off the normal, the diffuse term becomes ×{0}; the formula's ×{1}.",
    ),
    (
        "measure.diffuse_behind",
        "With the light behind the surface (127° off the normal), the diffuse term is {0}; the formula's is {1}.",
    ),
    (
        "measure.specular_peak",
        "With the camera on the mirror direction R, the specular term is {0}; the formula's is {1}.",
    ),
    (
        "measure.specular_behind",
        "With the camera 115° away from R (V·R < 0) and n = 1, the specular term is {0}; the formula's is {1}.",
    ),
    (
        "measure.specular_direction",
        "With the camera swept through the plane of N and L, the highlight is brightest {0}° from the normal; the formula's at {1}°.",
    ),
    (
        "measure.specular_exponent",
        "With the camera {0}° off R, the specular term falls as cos^{2} at n = {1} and cos^{5} at n = {4}; the formula's as cos^{3} and cos^{6}.",
    ),
    ("measure.other", "Probe {0}: yours {1}, the formula's {2}."),
    (
        "measure.not_finite",
        "Your function returns a value that is not a number (NaN or ∞) on the probes {0}.",
    ),
    (
        "measure.bright",
        "With Ip three times as bright (I above 1), your answer after the app's clamp is {0}; the formula's is {1}.",
    ),
    (
        "measure.light_behind",
        "With the light behind the surface (N·L < 0) and the camera on R, the specular term is {0}; the formula's is {1}.",
    ),
    (
        "measure.low_shininess",
        "With n = 2 and the camera 30° off R, the specular term is {0}; the formula's is {1}.",
    ),
    (
        "measure.nearer",
        "With the light moved to half its distance along the same ray, the {0} term becomes ×{1}; the formula's ×{2}.",
    ),
    (
        "measure.near_light",
        "With the light at d = 0.5 (closer than 1) and Ip a quarter, the {0} term becomes ×{1}; the formula's ×{2}.",
    ),
];
