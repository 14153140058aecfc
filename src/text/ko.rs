//! 한국어 (Korean): the ids of `en.rs`, in the lecture's words (주변 조명, 산란반사 조명,
//! 거울반사 조명, 조명 색, 공전, 켜기/끄기…).

/// `(id, text)`; `{0}`, `{1}`… are filled in where the text is shown.
pub(super) const TEXTS: &[(&str, &str)] = &[
    // 모든 장면의 공통 키.
    ("key.quit", "종료"),
    ("key.next_scene", "다음 장면"),
    ("key.help", "이 도움말 보이기 / 숨기기"),
    ("key.panel", "조절 패널 (창)"),
    ("key.shading", "셰이딩: 플랫 / 고라우드 / 퐁 (차례로)"),
    ("key.specular_model", "거울반사: 퐁 (V·R) ↔ 블린-퐁 (N·H)"),
    ("key.compare", "플랫, 고라우드, 퐁 셰이딩 나란히 ↔ 하나만"),
    ("key.formula", "내 공식 (--formula 파일) ↔ 강의의 공식"),
    (
        "key.render_scale",
        "렌더 배율: 자동 / 1 / 0.75 / 0.5 / 0.375 / 0.25 (창, 차례로)",
    ),
    ("key.screenshot", "스크린샷 저장 (창)"),
    // 도움말과 `phong-lab keys`.
    ("help.title", "키 (F1)"),
    ("help.held_repeats", "{0} (누르고 있으면 반복)"),
    ("help.key", "키"),
    ("help.action", "동작"),
    ("help.every_scene", "모든 장면"),
    ("help.no_keys", "이 장면만의 키는 없습니다."),
    // 조명 키.
    ("light.colour", "조명 색: 다음 / 이전"),
    ("light.on_off", "조명 켜기 / 끄기 (끄면 주변 조명만)"),
    ("light.stop", "조명 공전 멈추기"),
    // 조명 상태.
    ("status.light_colour", "조명 색"),
    ("status.light", "조명"),
    ("status.light_motion", "조명 움직임"),
    ("value.on", "켜짐"),
    ("value.off_ambient_only", "꺼짐 (주변 조명만)"),
    ("value.revolving_sign", "공전 중 {0}"),
    ("value.revolving", "공전 중"),
    ("value.still", "멈춤"),
    ("colour.white", "흰색"),
    ("colour.yellow", "노란색"),
    ("colour.cyan", "청록색"),
    ("colour.magenta", "자홍색"),
    ("colour.custom", "사용자 지정"),
    // 태양계 (실습 15 + 20).
    ("solar.title", "태양, 행성, 달 (실습 15 + 20)"),
    (
        "solar.light_revolve",
        "조명이 태양의 y축에 대해 양 / 음 방향으로 공전 (한 번 더: 멈춤)",
    ),
    ("solar.projection", "직교 / 원근 투영"),
    ("solar.models", "솔리드 / 와이어프레임"),
    (
        "solar.rotate_all",
        "모든 객체를 태양의 y축에 대해 양 / 음 방향으로 회전",
    ),
    (
        "solar.rotate_orbits",
        "행성, 달, 궤도를 z축에 대해 양 / 음 방향으로 회전",
    ),
    ("solar.move_z", "모든 객체를 앞 / 뒤로 이동 (z)"),
    ("solar.move_y", "모든 객체를 위 / 아래로 이동"),
    ("solar.move_x", "모든 객체를 왼쪽 / 오른쪽으로 이동"),
    ("solar.animation", "행성과 달 공전 / 멈춤"),
    ("solar.textures", "텍스처 켜기 / 끄기 (지구는 세계 지도)"),
    ("status.planets_and_moons", "행성과 달"),
    ("status.projection", "투영"),
    ("value.orthographic", "직교"),
    ("value.perspective", "원근"),
    ("status.models", "모델"),
    ("value.solid", "솔리드"),
    ("value.wireframe", "와이어프레임"),
    // 크레인 (실습 17 + 21).
    ("crane.title", "크레인 (실습 17 + 21)"),
    (
        "crane.light_revolve",
        "조명이 화면 중심의 y축 기준으로 양 / 음 방향으로 공전 (한 번 더: 멈춤)",
    ),
    ("crane.stop", "모든 움직임 멈추기 (조명, 크레인, 카메라)"),
    (
        "crane.lower_body",
        "아래 몸체가 x축을 따라 양 / 음 방향으로 이동 (한 번 더: 멈춤)",
    ),
    (
        "crane.middle_body",
        "중간 몸체가 y축에 대해 양 / 음 방향으로 회전 (한 번 더: 멈춤)",
    ),
    (
        "crane.arms",
        "팔이 z축에 대해 서로 반대 방향으로 흔들림, ±90° (한 번 더: 멈춤)",
    ),
    (
        "crane.camera_z",
        "카메라가 z축을 따라 양 / 음 방향으로 이동",
    ),
    (
        "crane.camera_x",
        "카메라가 x축을 따라 양 / 음 방향으로 이동",
    ),
    (
        "crane.camera_turn",
        "카메라가 자신의 y축에 대해 양 / 음 방향으로 회전",
    ),
    (
        "crane.camera_orbit",
        "카메라가 화면 중심의 y축에 대해 양 / 음 방향으로 공전 (한 번 더: 멈춤)",
    ),
    (
        "crane.headlamp",
        "헤드램프 켜기 / 끄기 (중간 몸체의 스포트라이트)",
    ),
    ("status.headlamp", "헤드램프"),
    ("crane.reset", "모든 움직임과 카메라를 처음 상태로"),
    ("status.lower_body", "아래 몸체"),
    ("status.middle_body", "중간 몸체"),
    ("status.arms", "팔"),
    ("status.camera_orbit", "카메라 공전"),
    // 눈 (실습 22).
    ("snow.title", "눈 내리는 장면 (실습 22)"),
    (
        "snow.light_revolve",
        "조명이 z축에 대해 양 / 음 방향으로 공전 (한 번 더: 멈춤)",
    ),
    (
        "snow.light_distance",
        "조명을 가까이 / 멀리 (원의 반지름 − / + 0.5, 2…15)",
    ),
    ("snow.intensity", "조명 세기 + / − 1 (0…20)"),
    ("snow.toggle_snow", "눈 내리기 / 멈추기"),
    (
        "snow.camera_orbit",
        "카메라가 y축에 대해 양 / 음 방향으로 공전 (한 번 더: 멈춤)",
    ),
    ("snow.reset", "모두 처음 상태로 (조명, 눈, 공전, 카메라)"),
    ("status.light_orbit", "조명 궤도"),
    ("value.light_orbit", "반지름 {0}, {1}° 위치"),
    ("status.light_intensity", "조명 세기"),
    ("status.snow", "눈"),
    ("value.falling", "내리는 중"),
    // 텍스처 실습 (실습 23 + 25).
    ("texture.title", "텍스처 실습 (실습 23 + 25)"),
    ("texture.shape", "정육면체 ↔ 피라미드"),
    (
        "texture.turn_x",
        "x축에 대해 양 / 음 방향으로 회전 (한 번 더: 멈춤)",
    ),
    (
        "texture.turn_y",
        "y축에 대해 양 / 음 방향으로 회전 (한 번 더: 멈춤)",
    ),
    ("texture.stop", "회전 멈추기"),
    ("texture.texture", "텍스처 켜기 / 끄기 (끄면 C는 재질 색만)"),
    ("texture.lighting", "조명 켜기 / 끄기 (끄면 픽셀 = C)"),
    (
        "texture.filter",
        "필터: 다음 / 이전 (최근접, 선형, 밉맵 순서)",
    ),
    ("texture.background", "배경 이미지 켜기 / 끄기 (실습 25)"),
    ("texture.camera", "카메라를 가까이 / 멀리 (2.5…30)"),
    ("texture.reset", "모두 처음 상태로"),
    ("status.shape", "모양"),
    ("value.cube", "정육면체"),
    ("value.pyramid", "피라미드"),
    ("status.turning", "회전"),
    ("value.turning", "{0}축 {1} 방향"),
    ("status.texture", "텍스처"),
    ("status.lighting", "조명 계산"),
    ("value.off", "꺼짐"),
    ("status.filter", "필터"),
    ("value.nearest", "최근접"),
    ("value.linear", "선형"),
    ("value.mipmap", "밉맵"),
    ("status.background", "배경"),
    ("status.camera_distance", "카메라 거리"),
    // 겨울 (실습 24).
    ("winter.title", "겨울 장면 (실습 24)"),
    (
        "winter.camera_height",
        "카메라를 0.1씩 아래로 / 위로 (0.5…10)",
    ),
    (
        "winter.camera_turn",
        "카메라가 y축에 대해 10°씩 양 / 음 방향으로 회전",
    ),
    (
        "winter.light_turn",
        "방향성 조명의 방향이 y축에 대해 15°씩 양 / 음 방향으로 회전",
    ),
    ("status.light_direction", "조명 방향"),
    ("status.camera", "카메라"),
    ("value.camera_height_turn", "높이 {0}, 회전 {1}°"),
    // 프로브.
    ("probe.title", "프로브: 구 하나, 조명 하나"),
    // 클릭으로 고르는 객체의 이름.
    ("object.sun", "태양"),
    ("object.planet", "행성"),
    ("object.moon", "달"),
    ("object.floor", "바닥"),
    ("object.lower_body", "아래 몸체"),
    ("object.middle_body", "중간 몸체"),
    ("object.left_arm", "왼쪽 팔"),
    ("object.right_arm", "오른쪽 팔"),
    ("object.centre", "가운데 구"),
    ("object.red", "빨간 구"),
    ("object.green", "초록 구"),
    ("object.blue", "파란 구"),
    ("object.flake", "눈송이"),
    ("object.probe_sphere", "프로브 구"),
    ("object.cube_face", "정육면체 면"),
    ("object.pyramid_face", "피라미드 면"),
    ("object.light", "조명"),
    ("object.headlamp", "헤드램프"),
    ("object.background", "배경"),
    ("object.ground", "땅"),
    ("object.snowman_base", "눈사람 아래"),
    ("object.snowman_middle", "눈사람 가운데"),
    ("object.snowman_head", "눈사람 머리"),
    ("object.eye", "눈"),
    ("object.button", "단추"),
    ("object.nose", "코"),
    ("object.ice_cube", "얼음 정육면체"),
    // 조절 패널 (F2).
    ("compare.flat", "플랫 셰이딩"),
    ("compare.gouraud", "고라우드 셰이딩"),
    ("compare.phong", "퐁 셰이딩"),
    ("curves.title", "공식의 그래프"),
    ("curves.inspected", "검사한 점"),
    ("panel.title", "조명 실습실 (F2)"),
    ("panel.material", "재질"),
    ("panel.all_objects", "모든 객체"),
    ("panel.click_an_object", "객체를 클릭하세요"),
    ("panel.selected", "선택: {0}"),
    ("panel.shininess", "광택 계수 n"),
    ("panel.light", "조명"),
    ("panel.light_on", "켜기 (끄면 주변 조명만)"),
    ("panel.intensity", "세기"),
    ("panel.attenuation", "감쇠"),
    ("panel.no_attenuation", "없음"),
    ("panel.inverse_distance", "1/d"),
    ("panel.quadratic", "2차식"),
    ("panel.light_kind", "종류"),
    ("panel.point_light", "점 조명"),
    ("panel.directional_light", "방향성 조명"),
    ("panel.spot_light", "스포트라이트"),
    ("panel.direction", "방향 D"),
    ("panel.cone", "원뿔 안 / 밖"),
    ("panel.formula", "조명 공식"),
    ("panel.shading", "셰이딩"),
    ("panel.specular_model", "거울반사"),
    ("panel.phong_specular", "퐁 (V·R)"),
    ("panel.blinn_phong_specular", "블린-퐁 (N·H)"),
    ("panel.texture", "텍스처"),
    ("panel.own_image", "원래 이미지 (없으면 체커)"),
    ("panel.checker", "체커"),
    ("panel.earth", "지구"),
    ("panel.reset", "처음 값으로"),
    ("panel.screenshot", "스크린샷 (F12): {0}"),
    ("panel.frame_time", "프레임 {0} ms ({1} fps)"),
    ("panel.frame_time_measuring", "프레임 시간: 측정 중…"),
    ("shading.flat", "플랫"),
    ("shading.gouraud", "고라우드"),
    ("shading.phong", "퐁"),
    ("term.ambient", "주변 조명"),
    ("term.diffuse", "산란반사 조명"),
    ("term.specular", "거울반사 조명"),
    ("formula.term_off", "[{0}: 꺼짐]"),
    ("formula.cone", "원뿔"),
    ("formula.pixel", "픽셀"),
    // 공식 검사기 (객체를 클릭).
    ("inspector.no_distance", "없음: 방향성 조명에는 d가 없음"),
    ("inspector.cone", "스포트라이트 원뿔 계수"),
    ("inspector.title", "조명 공식 검사기"),
    ("inspector.point", "점 {0}  ·  픽셀 ({1}, {2})"),
    (
        "inspector.legend",
        "N 흰색 · L 노란색 · V 청록색 · R 자홍색",
    ),
    ("inspector.formula_8bit", "공식, 8비트"),
    ("inspector.gpu_pixel", "GPU 픽셀"),
    ("inspector.difference", "GPU − {0}"),
    ("inspector.mode_value", "{0} 계산값"),
    ("inspector.mode_loss", "{0} − 퐁, 8비트"),
    ("inspector.reading", "읽는 중…"),
    ("inspector.mip_level", "밉맵 단계"),
    ("inspector.texel", "텍셀 ({0}, {1}), 단계 {2}"),
    ("inspector.texture_color", "C = 텍셀 × 색"),
    (
        "inspector.not_phong",
        "위의 값은 이 점에서 픽셀마다 계산한 공식입니다 (퐁 셰이딩). {0} 셰이딩은 다른 곳에서 계산합니다: 플랫 셰이딩은 삼각형마다 한 번, 첫 꼭짓점에서 면의 법선으로; 고라우드 셰이딩은 꼭짓점마다 계산하고 색을 보간합니다. \"{0} − 퐁\"이 이 모드가 잃는 값입니다.",
    ),
    // 핫 리로드 중 셰이더 문제.
    ("shader.title", "셰이더 오류"),
    (
        "shader.rejected",
        "고친 셰이더가 컴파일되지 않습니다. 마지막으로 컴파일된 버전을 사용합니다:",
    ),
    (
        "shader.deleted",
        "셰이더 파일이 삭제되었습니다. 전에 불러온 버전을 계속 사용합니다:",
    ),
    (
        "shader.failing",
        "셰이더를 컴파일하지 못했습니다. 이 셰이더를 쓰는 객체는 그려지지 않습니다:",
    ),
    ("exercise.1.title", "주변 조명"),
    ("exercise.2.title", "산란반사 조명"),
    ("exercise.3.title", "거울반사 조명"),
    ("exercise.4.title", "거리 인자 1/d"),
    (
        "exercise.5.title",
        "구로 셰이딩: 정점마다 계산하는 조명 공식",
    ),
    ("exercise.6.title", "텍스처: C는 텍셀 곱하기 객체 색상"),
    ("exercise.7.title", "스포트라이트"),
    (
        "exercise.1.lesson",
        "주변 조명 항과 객체 색상을 계산하세요: 픽셀 = Ka·Ia × C.\n실습 자료의 코드:\n    vec3 ambient = ambientLight * lightColor;\n    vec3 result = ambient * objectColor;\n계약에서 Ka는 material.ka, Ia는 light.ambient, C는 material.color 입니다. \
색을 반환하면 앱이 0…1로 자릅니다. 아직 조명 방향은 필요 없습니다.",
    ),
    (
        "exercise.2.lesson",
        "산란반사 항을 더하세요: (Ka·Ia + Kd·max(N·L, 0)·Ip) × C, 실습 자료처럼 1/d는 없습니다.\n실습 자료의 코드:\n    vec3 normalVector = normalize(Normal);\n    vec3 lightDir = normalize(lightPos - FragPos);\n    float diffuseLight = max(dot(norm, lightDir), 0.0);\n    vec3 diffuse = diffuseLight * lightColor;\n    vec3 result = (ambient + diffuse) * objectColor;\n\
N은 fragment.normal로, 보간된 값이라 단위 길이가 아닙니다: 정규화하세요. L은 표면에서 조명을 향합니다: normalize(light.position − fragment.position). Ip는 light.color, Kd는 material.kd. 모두 월드 좌표계입니다.",
    ),
    (
        "exercise.3.lesson",
        "거울반사 항을 더하세요: (Ka·Ia + Kd·max(N·L, 0)·Ip + Ks·max(V·R, 0)^n·Ip) × C, 아직 1/d는 없습니다.\n실습 자료의 코드:\n    vec3 viewDir = normalize(viewPos - FragPos);\n    vec3 reflectDir = reflect(-lightDir, normVector);\n    float specularLight = max(dot(viewDir, reflectDir), 0.0);\n    specularLight = pow(specularLight, shininess);\n    vec3 specular = specularLight * lightColor;\n\
V는 표면에서 카메라를 향합니다: normalize(fragment.view_position − fragment.position). R = reflect(−L, N): WGSL의 reflect(e, n)은 들어오는 벡터 e를 반사하므로 −L을 넘기세요. n은 material.shininess, Ks는 material.ks. 블린의 N·H가 아니라 강의의 V·R입니다.",
    ),
    (
        "exercise.4.lesson",
        "강의의 전체 공식: I = Ka·Ia + (Ip / d)·(Kd·max(N·L, 0) + Ks·max(V·R, 0)^n), 픽셀 = I × C.\nd는 표면에서 조명까지의 거리 length(light.position − fragment.position)이며, 주변 조명 항이 아니라 산란반사 항과 거울반사 항을 나눕니다. 1/d²가 아니라 1/d입니다.",
    ),
    (
        "exercise.5.lesson",
        "구로 셰이딩: 실습 4의 공식을 fn vertex_color(vertex: Fragment, light: Light, material: Material) -> vec3<f32> 로 작성하세요. 앱은 버텍스 단계에서 각 정점마다(그 정점의 vertex.position, vertex.normal) 이 함수를 부르고 삼각형 위에서 색을 보간합니다. \
실습 자료의 구로 셰이더가 버텍스 셰이더에서 조명을 계산하는 것과 같습니다. 거친 구의 하이라이트를 퐁 셰이딩과 비교해 보세요: 삼각형을 따라갑니다.",
    ),
    (
        "exercise.6.lesson",
        "텍스처를 입힌 실습 4: C = texel(fragment.uv) × material.color, 그 다음은 이전처럼 I × C 입니다. texel(uv)는 경우마다 정해진 필터(nearest 또는 linear)로 묶인 이미지를 읽습니다. 텍셀의 바이트가 감마 없이 그대로 공식의 C입니다.",
    ),
    (
        "exercise.7.lesson",
        "스포트라이트의 실습 4: 산란반사 항과 거울반사 항에 원뿔 인자를 곱하고, 주변 조명 항에는 곱하지 않습니다.\ncos θ = dot(−L, light.direction) (D는 스포트라이트의 축, 단위 길이; L은 표면에서 조명으로),\n인자 = clamp((cos θ − light.cos_outer) / (light.cos_inner − light.cos_outer), 0, 1):\n\
안쪽 각 안에서는 1, 바깥 각 밖에서는 0, 그 사이는 선형으로 변합니다.",
    ),
    ("exercise.list.heading", "실습 목록"),
    ("exercise.list.no_file", "아직 파일 없음"),
    ("exercise.list.passed", "통과"),
    ("exercise.list.failed", "아직 통과 못 함"),
    ("exercise.list.unchecked", "아직 검사 안 함"),
    (
        "exercise.start.written",
        "{0} 파일을 만들었습니다. 고친 다음: phong-lab check {0}",
    ),
    ("exercise.start.kept", "{0} 파일이 이미 있어 그대로 둡니다."),
    ("check.case", "경우"),
    ("check.within", "2/255 이내"),
    ("check.worst", "최대 오차"),
    ("check.pass", "통과"),
    ("check.yes", "예"),
    ("check.no", "아니요"),
    ("check.passed", "{0}: 실습 {1} 통과 ({2}개 경우 중 {2}개)."),
    (
        "check.failed",
        "{0}: 실습 {1} 아직 통과 못 함 ({3}개 경우 중 {2}개).",
    ),
    (
        "check.timed_out",
        "{0}: {1}초가 지나 멈췄습니다: 셰이더가 끝나지 않습니다 (끝나지 않는 반복문?).",
    ),
    (
        "check.unknown_difference",
        "알려진 실수나 한 항만으로는 설명되지 않게 다릅니다. 차이 이미지(--out DIR)를 보세요.",
    ),
    (
        "check.gpu_refused",
        "{0}: GPU가 셰이더를 받아들이지 않았습니다: {1}",
    ),
    ("check.term_missing", "{0} 항이 빠졌습니다."),
    (
        "check.term_scaled",
        "{0} 항이 있어야 할 값의 약 {1}배입니다.",
    ),
    ("term.name.ambient", "주변 조명"),
    ("term.name.diffuse", "산란반사 조명"),
    ("term.name.specular", "거울반사 조명"),
    (
        "probe.no_coefficient",
        "{0} 항에 {1}이(가) 곱해지지 않았습니다: 계수를 모두 0으로 해도 남아 있습니다.",
    ),
    (
        "probe.not_zero",
        "Ka, Kd, Ks가 모두 0인데 결과가 검은색이 아니라 {0}입니다: 각 항에는 그 계수를 곱합니다.",
    ),
    (
        "probe.swapped_coefficient",
        "{0} 항에 {2} 대신 {1}을(를) 곱했습니다.",
    ),
    (
        "probe.ks_in_power",
        "Ks가 거듭제곱 안에 있습니다: Ks를 절반으로 하면 거울반사 항이 0.5^n배가 됩니다. Ks × pow(max(V·R, 0), n)입니다.",
    ),
    (
        "probe.direction",
        "하이라이트가 카메라가 법선에서 {0}°일 때 가장 밝은데, 거울 방향 R은 {1}°입니다 (조명의 반대편): R = reflect(−L, N) = 2(N·L)N − L, V = normalize(fragment.view_position − fragment.position).",
    ),
    (
        "probe.too_narrow",
        "하이라이트가 V가 정확히 거울 방향 R일 때만 있습니다: 지수가 material.shininess보다 훨씬 큽니다. pow(max(V·R, 0.0), material.shininess).",
    ),
    (
        "probe.cone_inverted",
        "스포트라이트가 축 방향으로는 어둡고 비추지 않는 곳을 밝힙니다: cos θ = dot(−L, light.direction) (L은 표면에서 조명으로), 계수 = clamp((cos θ − light.cos_outer) / (light.cos_inner − light.cos_outer), 0.0, 1.0), 안쪽 각 안에서 1.",
    ),
    (
        "probe.camera_in_term",
        "카메라가 시선을 따라 물러나면 {0} 항이 변하는데, 그 항에는 카메라가 없습니다: L과 d는 표면에서 조명까지, light.position − fragment.position입니다.",
    ),
    (
        "probe.texture_channels",
        "텍셀의 채널을 .{0}로 읽습니다: C = texel(fragment.uv) × material.color, 빨강은 빨강과 곱합니다.",
    ),
    (
        "probe.cone_specular",
        "거울반사 항이 스포트라이트의 원뿔에 들어 있지 않습니다: 바깥쪽 각 너머에서도 밝습니다. 원뿔 계수는 산란반사와 거울반사 항에 곱합니다.",
    ),
    (
        "probe.two_sided",
        "산란반사 항이 조명 반대쪽도 밝힙니다: abs()가 아니라 max(dot(N, L), 0.0)입니다 (뒷면은 빛을 받지 않습니다).",
    ),
    (
        "probe.direction_normal",
        "하이라이트가 카메라가 법선 방향일 때 가장 밝은데, 거울 방향 R은 법선에서 35° 떨어져 있습니다: 항이 V·R이 아니라 N·V나 N·(L + V)를 따릅니다 (중간 벡터는 정규화해야 하고, 강의의 항은 R = reflect(−L, N)인 V·R입니다).",
    ),
    (
        "probe.dark_at_distance",
        "{0} 항이 조명 거리 2에서는 어둡고 거리 1에서는 밝습니다: 거리 계수가 틀렸습니다. Ip / d, d = length(light.position − fragment.position)는 실수입니다.",
    ),
    (
        "probe.color_added",
        "Ka, Kd, Ks가 모두 0인데 결과가 C입니다: 색을 더했습니다. 픽셀은 I × C입니다 (material.color를 곱합니다).",
    ),
    ("probe.also", "그 밖에:"),
    (
        "probe.black",
        "함수가 모든 입력에 검은색을 돌려줍니다. 공식을 작성하세요 (phong-lab exercise start {0} 이 설명을 보여 줍니다).",
    ),
    (
        "probe.not_finite",
        "함수가 탐침 {0}에서 수가 아닌 값(NaN 또는 ∞)을 돌려줍니다. 흔한 원인: 길이 0인 벡터의 normalize(), 0으로 나누기, 음수의 pow().",
    ),
    ("probe.missing", "{0} 항이 빠졌습니다: {1}입니다."),
    (
        "probe.unwanted",
        "실습 {1}에는 아직 없는 {0} 항이 있습니다. 빼세요.",
    ),
    (
        "probe.value",
        "{0} 항만의 값이 {1}인데 공식은 {2}입니다: {3}입니다.",
    ),
    (
        "probe.follows_missing",
        "{0} 항이 {1}에 따라 변하지 않습니다: {2}입니다.",
    ),
    (
        "probe.follows_extra",
        "{0} 항이 그 항에 없는 {1}에 따라 변합니다: {2}입니다.",
    ),
    (
        "probe.follows_scaled",
        "{1}을(를) 절반으로 하면 {0} 항이 ×{3}로 되는데 공식은 ×{4}입니다: {2}입니다.",
    ),
    (
        "probe.ia_ip_ambient",
        "주변 조명 항에 Ia(light.ambient) 대신 Ip(light.color)를 썼습니다: Ka·Ia = material.ka × light.ambient입니다.",
    ),
    (
        "probe.ia_ip_light",
        "{0} 항에 Ip(light.color) 대신 Ia(light.ambient)를 썼습니다.",
    ),
    (
        "probe.distance",
        "{0} 항이 d^{1}로 줄어드는데 공식은 d^{2}입니다: {3}.",
    ),
    (
        "probe.hint.no_distance",
        "d로 한 번 나누세요, Ip / d, d = length(light.position − fragment.position)",
    ),
    (
        "probe.hint.unwanted_distance",
        "이 실습에는 아직 1/d가 없습니다 (강의 자료의 코드)",
    ),
    (
        "probe.hint.square",
        "1/d²입니다. 강의의 공식은 d로 한 번 나눕니다",
    ),
    (
        "probe.hint.distance",
        "d는 표면에서 조명까지의 거리 length(light.position − fragment.position)입니다",
    ),
    (
        "probe.light_not_normalized",
        "L이 정규화되지 않았습니다: 산란반사 항이 조명 거리에 대해 d^{0}로 변하는데 공식은 d^{1}입니다. L = normalize(light.position − fragment.position).",
    ),
    (
        "probe.normal",
        "fragment.normal이 길어지면 결과가 변합니다: normalize(fragment.normal)을 쓰세요 (보간된 법선은 단위 길이가 아닙니다).",
    ),
    (
        "probe.view_length",
        "카메라가 시선을 따라 뒤로 물러나면 {0} 항이 변합니다: V는 방향입니다, normalize(fragment.view_position − fragment.position).",
    ),
    (
        "probe.origin",
        "점, 조명, 카메라를 함께 옮기면 {0} 항이 변합니다: 방향을 세계 원점에서 재고 있습니다. L = light.position − fragment.position, V = fragment.view_position − fragment.position.",
    ),
    (
        "probe.point_light",
        "{0} 항이 점 조명에는 없는 light.direction이나 원뿔(light.cos_inner, light.cos_outer)에 따라 변합니다.",
    ),
    (
        "probe.cosine",
        "조명이 점 둘레를 돌 때 산란반사 항이 N·L을 따르지 않습니다 (×{0}, 공식의 cos 60° / cos 35°는 ×{1}): N·L = dot(normalize(fragment.normal), normalize(light.position − fragment.position)).",
    ),
    (
        "probe.diffuse_negative",
        "조명이 표면 뒤에 있을 때 산란반사 항이 음수(또는 수가 아님)입니다: max(dot(N, L), 0.0).",
    ),
    (
        "probe.back_lit",
        "조명 반대쪽이 밝고 조명을 향한 쪽이 어둡습니다: L이 조명에서 표면을 향합니다. L = normalize(light.position − fragment.position).",
    ),
    (
        "probe.peak",
        "V가 거울 방향 R일 때 거울반사 항이 {0}인데 공식은 {1}입니다 (최대값 Ks·Ip).",
    ),
    (
        "probe.shininess",
        "하이라이트가 n = {1}에서 (V·R)^{0}로 (n = {3}에서 ^{2}로) 줄어듭니다: 지수는 material.shininess입니다.",
    ),
    (
        "probe.shininess_fixed",
        "하이라이트가 material.shininess에 따라 좁아지지 않습니다 (지수 측정값: n = {1}에서 {0}, n = {3}에서 {2}): pow(max(V·R, 0.0), material.shininess).",
    ),
    (
        "probe.specular_negative",
        "V·R < 0인 곳에서 거울반사 항이 음수이거나 수가 아닙니다: pow(max(dot(V, R), 0.0), n).",
    ),
    (
        "probe.wrong_side",
        "하이라이트가 반대쪽에 있습니다 (V·R < 0인 곳에 보이고 V = R인 곳은 어둡습니다): R = reflect(−L, N) (reflect는 들어오는 방향을 받습니다), V = normalize(fragment.view_position − fragment.position).",
    ),
    (
        "probe.blinn",
        "Blinn의 (N·H)^n입니다: 강의의 거울반사 항은 R = reflect(−L, N)인 max(V·R, 0)^n입니다.",
    ),
    (
        "probe.cone_inside",
        "안쪽 각 안에서 빛이 스포트라이트 축 위의 {0}배입니다: 안쪽 각 안에서는 원뿔 계수가 1입니다, clamp((cos θ − cos_outer) / (cos_inner − cos_outer), 0.0, 1.0).",
    ),
    (
        "probe.cone_outside",
        "바깥쪽 각 너머에서 빛이 스포트라이트 축 위의 {0}배입니다: 남지 않아야 합니다 (원뿔 계수는 그곳에서 0, clamp).",
    ),
    (
        "probe.cone_between",
        "안쪽 각과 바깥쪽 각 사이에서 빛이 스포트라이트 축 위의 {0}배인데 공식의 원뿔 계수는 {1}입니다: (cos θ − cos_outer) / (cos_inner − cos_outer), cos θ = dot(−L, light.direction).",
    ),
    (
        "probe.cone_missing",
        "빛이 스포트라이트의 원뿔에서 멈추지 않습니다: 산란반사와 거울반사 항에 clamp((cos θ − light.cos_outer) / (light.cos_inner − light.cos_outer), 0.0, 1.0)을 곱하세요, cos θ = dot(−L, light.direction).",
    ),
    (
        "probe.ambient_cone",
        "주변 조명 항이 스포트라이트의 원뿔에 따라 변합니다: 원뿔은 산란반사와 거울반사 항에만 곱합니다.",
    ),
    (
        "probe.texture_missing",
        "{0} 항에 texel(fragment.uv)가 곱해지지 않았습니다: C = texel(fragment.uv) × material.color가 I 전체에 곱해집니다.",
    ),
    (
        "probe.texture_where",
        "텍스처를 {0}에서 읽습니다: fragment.uv에서 읽으세요.",
    ),
    (
        "probe.texture_value",
        "텍스처가 있는 {0} 항이 {1}인데 공식은 {2}입니다: C = texel(fragment.uv) × material.color.",
    ),
    (
        "probe.images",
        "함수의 모든 탐침이 공식과 같지만 경우 '{0}'가 다릅니다: 그 차이 이미지를 보세요 (--out DIR).",
    ),
    (
        "probe.per_pixel",
        "공식을 픽셀마다 계산합니다 (fn shade): 실습 5는 정점마다, fn vertex_color에서 계산합니다.",
    ),
    (
        "probe.formula.ambient",
        "Ka·Ia (material.ka × light.ambient)에 C를 곱한 것",
    ),
    (
        "probe.formula.diffuse",
        "Kd·max(N·L, 0)·Ip{0}{1} (material.kd, light.color)에 C를 곱한 것",
    ),
    (
        "probe.formula.specular",
        "Ks·max(V·R, 0)^n·Ip{0}{1} (material.ks, material.shininess, light.color)에 C를 곱한 것",
    ),
    ("probe.input.ka", "주변 조명 계수 Ka(material.ka)"),
    ("probe.input.kd", "산란반사 계수 Kd(material.kd)"),
    ("probe.input.ks", "거울반사 계수 Ks(material.ks)"),
    ("probe.input.ia", "주변 조명 색 Ia(light.ambient)"),
    ("probe.input.ip", "조명 색 Ip(light.color)"),
    ("probe.input.color", "C의 빨강 채널(material.color.r)"),
    (
        "exercise.key.sphere",
        "고운 구 / 거친 구 (64 × 32 / 16 × 8)",
    ),
    (
        "exercise.light_revolve",
        "조명이 구의 y축을 중심으로 공전 + / − (다시: 멈춤)",
    ),
    ("exercise.view.yours", "내 셰이더"),
    ("exercise.view.expected", "정답"),
    ("exercise.view.difference", "차이 × 32"),
    ("exercise.panel.checking", "경우들을 검사하는 중…"),
    ("exercise.panel.lesson", "학습 내용"),
    ("exercise.panel.verdict", "채점 결과"),
    (
        "exercise.panel.compile_error",
        "파일이 컴파일되지 않습니다. 마지막으로 성공한 버전을 그립니다:",
    ),
    (
        "exercise.scene_title",
        "실습 모드 — `phong-lab exercise N [FILE]`",
    ),
    (
        "exercise.key.orbit",
        "카메라가 구의 y축을 중심으로 공전 + / − (다시: 멈춤)",
    ),
    (
        "exercise.panel.view_passes",
        "지금 보이는 화면 (저장할 때): 맞음 (2/255 이내 {0} %).",
    ),
    (
        "exercise.panel.view_fails",
        "지금 보이는 화면 (저장할 때): 틀림 (2/255 이내 {0} %).",
    ),
    // 장면을 밝히는 내 공식 (`--formula 파일`).
    ("formula.title", "내 공식 (F6)"),
    ("formula.yours", "내 공식으로 조명: {0} (F6: 강의의 공식)"),
    ("formula.course", "강의의 공식으로 조명 (F6: 내 공식)"),
    (
        "formula.course_lit",
        "{0}: 강의의 공식으로 조명 (실습 {1}은 이 조명을 다루지 않음)",
    ),
    (
        "formula.error_kept",
        "파일이 컴파일되지 않아 마지막으로 성공한 버전을 그립니다:",
    ),
    (
        "formula.gone",
        "{0} 파일이 없어 마지막으로 성공한 버전을 그립니다.",
    ),
    // Gradescope의 results.json (`check --format gradescope`).
    (
        "gradescope.missing",
        "제출물에 이 실습의 파일이 없습니다 ({0}).",
    ),
    ("gradescope.summary", "실습 {1}개 중 {0}개 통과."),
    // 렌더 배율 (`--render-scale`, F7).
    ("render_scale.status", "렌더 배율"),
    ("render_scale.auto", "{0} (자동)"),
    (
        "inspector.scaled",
        "렌더 배율 {0}로 그림: 커서 아래 픽셀은 작게 그린 그림의 픽셀입니다 (모든 픽셀은 F7로 1).",
    ),
    ("part.ambient", "주변 조명 항 Ka·Ia에서:"),
    ("part.diffuse", "산란반사 항 Kd·max(N·L, 0)·Ip에서:"),
    ("part.specular", "거울반사 항 Ks·max(V·R, 0)^n·Ip에서:"),
    ("part.distance", "거리 감쇠(1/d)에서:"),
    ("part.cone", "스포트라이트의 원뿔 계수에서:"),
    ("part.texture", "텍셀(C = texel(uv) ⊙ 색)에서:"),
    ("part.formula", "공식에서:"),
    ("repair.part", "{0}"),
    ("repair.line", "{0}번째 줄: {1}."),
    ("repair.becomes", "고치면 {0}번째 줄은 {1}입니다."),
    ("repair.field", "{1}이(가) 와야 할 곳에 {0}을(를) 읽습니다"),
    ("repair.local", "{1}이(가) 와야 할 곳에 {0}을(를) 씁니다"),
    (
        "repair.sign_needed",
        "{0}에 빼기 부호가 필요합니다: 방향이 반대입니다",
    ),
    (
        "repair.sign_extra",
        "{0}의 빼기 부호는 필요 없습니다: 방향이 반대입니다",
    ),
    ("repair.reversed", "{0}의 방향이 반대입니다"),
    ("repair.normalize_added", "{0}이(가) 정규화되지 않았습니다"),
    (
        "repair.normalize_removed",
        "{0}의 normalize()는 필요 없습니다: 그 길이가 쓰입니다",
    ),
    (
        "repair.max_added",
        "{0}이(가) 0 이상으로 제한되지 않았습니다: 공식에는 max(…, 0.0)이 있습니다",
    ),
    ("repair.call_removed", "{0}의 {1}(…)은(는) 필요 없습니다"),
    (
        "repair.factor_removed",
        "{0}에 필요 없는 인자 {1}이(가) 곱해져 있습니다",
    ),
    ("repair.factor_added", "{0}에 인자 {1}이(가) 빠졌습니다"),
    (
        "repair.divisor_added",
        "{0}을(를) {1}(으)로 나누지 않았습니다",
    ),
    (
        "repair.squared",
        "{0}은(는) 한 번 나누지만 공식은 제곱으로 나눕니다: {1}",
    ),
    (
        "repair.unsquared",
        "{0}은(는) 제곱이지만 공식에는 {1}입니다",
    ),
    ("repair.arguments", "{0}에서 {1}의 인자 순서가 바뀌었습니다"),
    (
        "repair.number",
        "{0}은(는) 고정된 수이지만 공식에는 {1}입니다",
    ),
    ("repair.point", "{0}은(는) 점인데 방향이 와야 합니다: {1}"),
    ("repair.term_added", "{0}에 {1}이(가) 빠졌습니다"),
    (
        "measure.zero",
        "Ka = Kd = Ks = 0일 때 함수는 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.texture",
        "텍스처가 있을 때 uv = {1}에서 {0} 항은 {2}, 공식은 {3}입니다.",
    ),
    ("measure.cone.inside", "안쪽 각도 안에서"),
    ("measure.cone.outside", "바깥쪽 각도 밖에서"),
    ("measure.cone.away", "스포트라이트가 점의 반대쪽을 향할 때"),
    ("measure.cone.between", "안쪽과 바깥쪽 각도 사이에서"),
    (
        "measure.cone",
        "{0} 산란반사 항은 스포트라이트 축 위 값의 ×{1}, 공식은 ×{2}입니다.",
    ),
    (
        "measure.cone_specular",
        "원뿔 밖에서 거울반사 항은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.present",
        "{0} 항만 남기면 검은색입니다. 공식은 {1}입니다 ({2}).",
    ),
    (
        "measure.absent",
        "함수에 {0} 항 {1}이(가) 있지만 실습 {2}에는 없습니다.",
    ),
    (
        "measure.value",
        "{0} 항만 남기면 {1}, 공식은 {2}입니다 ({3}).",
    ),
    (
        "measure.follows",
        "{1}을(를) 절반으로 하면 {0} 항은 ×{2}, 공식은 ×{3}이 됩니다.",
    ),
    (
        "measure.distance",
        "조명을 같은 방향으로 두 배 멀리 옮기면 {0} 항은 d^{1}, 공식은 d^{2}처럼 변합니다.",
    ),
    (
        "measure.normal_length",
        "Fragment.normal을 2.5배 길게 하면 {0} 항은 ×{1}, 공식은 ×{2}입니다.",
    ),
    (
        "measure.camera_distance",
        "카메라를 같은 방향으로 두 배 멀리 옮기면 {0} 항은 ×{1}, 공식은 ×{2}입니다.",
    ),
    (
        "measure.moved",
        "점, 조명, 카메라를 모두 (4, −3, 5)만큼 옮기면 {0} 항은 ×{1}, 공식은 ×{2}입니다.",
    ),
    (
        "measure.spot_inputs",
        "점 조명의 light.direction과 원뿔을 바꾸면 {0} 항은 ×{1}, 공식은 ×{2}입니다.",
    ),
    (
        "measure.ambient_cone",
        "원뿔 밖에서 주변 조명 항은 ×{0}, 공식은 ×{1}입니다.",
    ),
    (
        "measure.cosine",
        "조명을 법선에서 35°에서 60°로 점 둘레로 옮기면 산란반사 항은 ×{0}, 공식은 ×{1}입니다.",
    ),
    (
        "measure.diffuse_behind",
        "조명이 표면 뒤(법선에서 127°)에 있을 때 산란반사 항은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.specular_peak",
        "카메라가 반사 방향 R 위에 있을 때 거울반사 항은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.specular_behind",
        "카메라가 R에서 115°(V·R < 0), n = 1일 때 거울반사 항은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.specular_direction",
        "카메라를 N과 L의 평면에서 돌리면 하이라이트가 법선에서 {0}°에서 가장 밝습니다. 공식은 {1}°입니다.",
    ),
    (
        "measure.specular_exponent",
        "카메라가 R에서 {0}° 벗어나면 거울반사 항은 n = {1}에서 cos^{2}, n = {4}에서 cos^{5}처럼 줄어듭니다. 공식은 cos^{3}과 cos^{6}입니다.",
    ),
    ("measure.other", "탐침 {0}: 함수 {1}, 공식 {2}."),
    (
        "measure.not_finite",
        "함수가 탐침 {0}에서 수가 아닌 값(NaN 또는 ∞)을 돌려줍니다.",
    ),
    (
        "measure.bright",
        "Ip를 세 배 밝게 하면(I가 1을 넘음) 앱이 자른 뒤 함수의 답은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.light_behind",
        "조명이 표면 뒤(N·L < 0)에 있고 카메라가 R 위에 있을 때 거울반사 항은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.low_shininess",
        "n = 2이고 카메라가 R에서 30° 벗어날 때 거울반사 항은 {0}, 공식은 {1}입니다.",
    ),
    (
        "measure.nearer",
        "조명을 같은 방향으로 절반 거리로 옮기면 {0} 항은 ×{1}, 공식은 ×{2}입니다.",
    ),
    (
        "measure.near_light",
        "조명이 d = 0.5(1보다 가까움)에 있고 Ip가 4분의 1일 때 {0} 항은 ×{1}, 공식은 ×{2}입니다.",
    ),
];
