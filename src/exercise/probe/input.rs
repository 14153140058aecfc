//! One call of the student's function as the probes make it: the contract's three arguments,
//! and their layout in the probe shader's buffer.

use bevy::math::{Vec2, Vec3};

/// `Fragment` of the contract.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentInput {
    /// `position`: the point, in world space.
    pub position: Vec3,
    /// `normal`: not unit length in general.
    pub normal: Vec3,
    /// `view_position`: the camera.
    pub view_position: Vec3,
    /// `uv`.
    pub uv: Vec2,
}

/// `Light` of the contract.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightInput {
    /// `position`.
    pub position: Vec3,
    /// `color`: Ip.
    pub color: Vec3,
    /// `ambient`: Ia.
    pub ambient: Vec3,
    /// `direction`: a spot's axis D, unit length.
    pub direction: Vec3,
    /// `cos_inner`.
    pub cos_inner: f32,
    /// `cos_outer`.
    pub cos_outer: f32,
}

/// `Material` of the contract.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialInput {
    /// `color`: C.
    pub color: Vec3,
    /// `ka`.
    pub ka: f32,
    /// `kd`.
    pub kd: f32,
    /// `ks`.
    pub ks: f32,
    /// `shininess`: n.
    pub shininess: f32,
}

/// One call of the student's function: its three arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeInput {
    /// The point.
    pub fragment: FragmentInput,
    /// The light.
    pub light: LightInput,
    /// The material.
    pub material: MaterialInput,
}

/// The number of `f32`s of one input on the GPU: eleven `vec4`s.
pub const GPU_FLOATS: usize = 44;

impl ProbeInput {
    /// The input as the probe shader reads it: eleven `vec4<f32>` (see `gpu_probe`).
    pub fn to_gpu(&self) -> [f32; GPU_FLOATS] {
        let (f, l, m) = (&self.fragment, &self.light, &self.material);
        let v4 = |v: Vec3| [v.x, v.y, v.z, 0.0];
        let rows: [[f32; 4]; 11] = [
            v4(f.position),
            v4(f.normal),
            v4(f.view_position),
            [f.uv.x, f.uv.y, 0.0, 0.0],
            v4(l.position),
            v4(l.color),
            v4(l.ambient),
            v4(l.direction),
            [l.cos_inner, l.cos_outer, 0.0, 0.0],
            v4(m.color),
            [m.ka, m.kd, m.ks, m.shininess],
        ];
        let mut out = [0.0; GPU_FLOATS];
        for (i, row) in rows.iter().enumerate() {
            out[i * 4..i * 4 + 4].copy_from_slice(row);
        }
        out
    }
}
