// expect: pass
// per-vertex formula with a struct of its own for the three terms, distance(), Korean comments
#import phong_lab::exercise::{Fragment, Light, Material}

// 세 가지 조명 성분
struct LightTerms {
    ambient: vec3<f32>,
    diffuse: f32,
    specular: f32,
}

fn compute_terms(p: vec3<f32>, nrm: vec3<f32>, eye: vec3<f32>, light: Light, material: Material) -> LightTerms {
    let n = normalize(nrm);
    let l = normalize(light.position - p);
    let v = normalize(eye - p);
    let r = reflect(-l, n);
    return LightTerms(
        material.ka * light.ambient,
        material.kd * max(dot(n, l), 0.0),
        material.ks * pow(max(dot(v, r), 0.0), material.shininess),
    );
}

// 고라우드: 버텍스마다 전체 조명 공식을 계산하고, 색은 보간된다
fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> {
    let t = compute_terms(vertex.position, vertex.normal, vertex.view_position, light, material);
    let d = distance(light.position, vertex.position);
    let i = t.ambient + light.color * ((t.diffuse + t.specular) / d);
    return material.color * i;
}
