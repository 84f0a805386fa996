//! The number kernel of the reference tracer: the float type it computes in ([`Real`], `f32` as
//! the shaders or `f64` as the oracle), and the few vector and matrix operations WGSL has.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Rem, Sub};

/// The float type the reference computes in: `f32` (as the shaders) or `f64` (the oracle).
pub trait Real:
    Copy
    + Send
    + Sync
    + Debug
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Rem<Output = Self>
    + Neg<Output = Self>
{
    /// A constant or an `f64` input, rounded to this type.
    fn of(x: f64) -> Self;
    /// Scene data, which is `f32` as in the uniform.
    fn of_f32(x: f32) -> Self;
    fn to_f64(self) -> f64;
    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn floor(self) -> Self;
    fn min(self, other: Self) -> Self;
    fn max(self, other: Self) -> Self;
    fn atan2(self, x: Self) -> Self;
    fn asin(self) -> Self;
    fn powf(self, e: Self) -> Self;
    /// `Method::Robust`'s origin for a ray leaving a surface at `p` on the side `n` points to.
    /// It depends on the format's precision, hence one per type.
    /// The gap between 1 and the next float: twice the unit roundoff.
    const EPSILON: f64;
}

macro_rules! real_ops {
    ($t:ty) => {
        fn to_f64(self) -> f64 {
            f64::from(self)
        }
        fn sqrt(self) -> Self {
            <$t>::sqrt(self)
        }
        fn abs(self) -> Self {
            <$t>::abs(self)
        }
        fn floor(self) -> Self {
            <$t>::floor(self)
        }
        fn min(self, other: Self) -> Self {
            <$t>::min(self, other)
        }
        fn max(self, other: Self) -> Self {
            <$t>::max(self, other)
        }
        fn atan2(self, x: Self) -> Self {
            <$t>::atan2(self, x)
        }
        fn asin(self) -> Self {
            <$t>::asin(self)
        }
        fn powf(self, e: Self) -> Self {
            <$t>::powf(self, e)
        }
    };
}

impl Real for f32 {
    fn of(x: f64) -> f32 {
        x as f32
    }
    fn of_f32(x: f32) -> f32 {
        x
    }
    real_ops!(f32);

    const EPSILON: f64 = f32::EPSILON as f64;
}

impl Real for f64 {
    fn of(x: f64) -> f64 {
        x
    }
    fn of_f32(x: f32) -> f64 {
        f64::from(x)
    }
    real_ops!(f64);

    const EPSILON: f64 = f64::EPSILON;
}

thread_local! {
    /// The arithmetic that [`Counted`] values did on this thread.
    static FLOP: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// The arithmetic [`Counted`] values did on this thread since the last call, and a fresh count.
pub fn take_flop() -> u64 {
    FLOP.with(|f| f.replace(0))
}

fn tick() {
    FLOP.with(|f| f.set(f.get() + 1));
}

/// An `f32` that counts the floating-point operations done with it, on the thread that does
/// them ([`take_flop`]): each `+`, `-`, `*`, `/`, `%` and square root is one, and so is each call
/// of `atan2`, `asin` and `pow` (a driver spends tens of instructions on one); comparisons,
/// `min`, `max`, `abs`, `floor` and negation count none. It computes what `f32` computes.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Counted(pub f32);

macro_rules! counted_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Counted {
            type Output = Counted;
            fn $method(self, other: Counted) -> Counted {
                tick();
                Counted(self.0 $op other.0)
            }
        }
    };
}

counted_op!(Add, add, +);
counted_op!(Sub, sub, -);
counted_op!(Mul, mul, *);
counted_op!(Div, div, /);
counted_op!(Rem, rem, %);

impl Neg for Counted {
    type Output = Counted;
    fn neg(self) -> Counted {
        Counted(-self.0)
    }
}

impl Real for Counted {
    fn of(x: f64) -> Counted {
        Counted(x as f32)
    }
    fn of_f32(x: f32) -> Counted {
        Counted(x)
    }
    fn to_f64(self) -> f64 {
        f64::from(self.0)
    }
    fn sqrt(self) -> Counted {
        tick();
        Counted(self.0.sqrt())
    }
    fn abs(self) -> Counted {
        Counted(self.0.abs())
    }
    fn floor(self) -> Counted {
        Counted(self.0.floor())
    }
    fn min(self, other: Counted) -> Counted {
        Counted(self.0.min(other.0))
    }
    fn max(self, other: Counted) -> Counted {
        Counted(self.0.max(other.0))
    }
    fn atan2(self, x: Counted) -> Counted {
        tick();
        Counted(self.0.atan2(x.0))
    }
    fn asin(self) -> Counted {
        tick();
        Counted(self.0.asin())
    }
    fn powf(self, e: Counted) -> Counted {
        tick();
        Counted(self.0.powf(e.0))
    }

    const EPSILON: f64 = f32::EPSILON as f64;
}

pub(crate) fn c<T: Real>(x: f64) -> T {
    T::of(x)
}

/// A 3-vector of [`Real`]s: `vec3f` with the few operations the shaders use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3<T> {
    pub x: T,
    pub y: T,
    pub z: T,
}

impl<T: Real> V3<T> {
    pub fn new(x: T, y: T, z: T) -> V3<T> {
        V3 { x, y, z }
    }

    pub fn splat(v: T) -> V3<T> {
        V3::new(v, v, v)
    }

    pub fn from_f64(a: [f64; 3]) -> V3<T> {
        V3::new(T::of(a[0]), T::of(a[1]), T::of(a[2]))
    }

    pub(crate) fn from_vec3(v: glam::Vec3) -> V3<T> {
        V3::new(T::of_f32(v.x), T::of_f32(v.y), T::of_f32(v.z))
    }

    pub fn to_f64(self) -> [f64; 3] {
        [self.x.to_f64(), self.y.to_f64(), self.z.to_f64()]
    }

    pub fn dot(self, o: V3<T>) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    pub fn length(self) -> T {
        self.dot(self).sqrt()
    }

    pub fn normalize(self) -> V3<T> {
        self / self.length()
    }

    pub(crate) fn get(self, axis: u32) -> T {
        match axis {
            0 => self.x,
            1 => self.y,
            _ => self.z,
        }
    }

    pub(crate) fn zip(self, o: V3<T>, f: impl Fn(T, T) -> T) -> V3<T> {
        V3::new(f(self.x, o.x), f(self.y, o.y), f(self.z, o.z))
    }

    pub(crate) fn min(self, o: V3<T>) -> V3<T> {
        self.zip(o, T::min)
    }

    pub(crate) fn max(self, o: V3<T>) -> V3<T> {
        self.zip(o, T::max)
    }

    pub(crate) fn abs(self) -> V3<T> {
        V3::new(self.x.abs(), self.y.abs(), self.z.abs())
    }

    pub(crate) fn set(&mut self, axis: u32, v: T) {
        match axis {
            0 => self.x = v,
            1 => self.y = v,
            _ => self.z = v,
        }
    }
}

impl<T: Real> Add for V3<T> {
    type Output = V3<T>;
    fn add(self, o: V3<T>) -> V3<T> {
        self.zip(o, |a, b| a + b)
    }
}

impl<T: Real> Sub for V3<T> {
    type Output = V3<T>;
    fn sub(self, o: V3<T>) -> V3<T> {
        self.zip(o, |a, b| a - b)
    }
}

/// Component by component, as WGSL's `vec3f * vec3f`.
impl<T: Real> Mul for V3<T> {
    type Output = V3<T>;
    fn mul(self, o: V3<T>) -> V3<T> {
        self.zip(o, |a, b| a * b)
    }
}

impl<T: Real> Mul<T> for V3<T> {
    type Output = V3<T>;
    fn mul(self, s: T) -> V3<T> {
        V3::new(self.x * s, self.y * s, self.z * s)
    }
}

/// Component by component, as WGSL's `vec3f / vec3f`.
impl<T: Real> Div for V3<T> {
    type Output = V3<T>;
    fn div(self, o: V3<T>) -> V3<T> {
        self.zip(o, |a, b| a / b)
    }
}

impl<T: Real> Div<T> for V3<T> {
    type Output = V3<T>;
    fn div(self, s: T) -> V3<T> {
        V3::new(self.x / s, self.y / s, self.z / s)
    }
}

impl<T: Real> Neg for V3<T> {
    type Output = V3<T>;
    fn neg(self) -> V3<T> {
        V3::new(-self.x, -self.y, -self.z)
    }
}

/// WGSL's `sign`: 0 at 0 (Rust's `signum` gives 1).
pub(crate) fn sign<T: Real>(x: T) -> T {
    if x > c(0.0) {
        c(1.0)
    } else if x < c(0.0) {
        c(-1.0)
    } else {
        c(0.0)
    }
}

/// WGSL's `reflect`.
pub(crate) fn reflect<T: Real>(d: V3<T>, n: V3<T>) -> V3<T> {
    d - n * (c::<T>(2.0) * n.dot(d))
}

/// WGSL's `refract`: the zero vector under total internal reflection.
pub(crate) fn refract<T: Real>(d: V3<T>, n: V3<T>, ratio: T) -> V3<T> {
    let cos = n.dot(d);
    let k = c::<T>(1.0) - ratio * ratio * (c::<T>(1.0) - cos * cos);
    if k < c(0.0) {
        return V3::splat(c(0.0));
    }
    d * ratio - n * (ratio * cos + k.sqrt())
}

/// A `mat4x4f`, column-major as glam and WGSL store it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct M4<T> {
    cols: [[T; 4]; 4],
}

impl<T: Real> M4<T> {
    pub(crate) fn from_mat4(m: glam::Mat4) -> M4<T> {
        M4 {
            cols: m.to_cols_array_2d().map(|col| col.map(T::of_f32)),
        }
    }

    /// `(m * vec4f(v, w)).xyz`.
    pub(crate) fn mul(&self, v: V3<T>, w: T) -> V3<T> {
        let c = &self.cols;
        let row = |r: usize| c[0][r] * v.x + c[1][r] * v.y + c[2][r] * v.z + c[3][r] * w;
        V3::new(row(0), row(1), row(2))
    }

    /// `abs(m's upper 3x3) * v`.
    pub(crate) fn abs_mul(&self, v: V3<T>) -> V3<T> {
        let c = &self.cols;
        let row = |r: usize| c[0][r].abs() * v.x + c[1][r].abs() * v.y + c[2][r].abs() * v.z;
        V3::new(row(0), row(1), row(2))
    }

    /// `abs(m[3].xyz)`, the translation's size.
    pub(crate) fn abs_translation(&self) -> V3<T> {
        self.translation().abs()
    }

    pub(crate) fn translation(&self) -> V3<T> {
        V3::new(self.cols[3][0], self.cols[3][1], self.cols[3][2])
    }

    pub(crate) fn set_translation(&mut self, t: V3<T>) {
        (self.cols[3][0], self.cols[3][1], self.cols[3][2]) = (t.x, t.y, t.z);
    }

    pub(crate) fn is_identity(&self) -> bool {
        (0..4).all(|i| (0..4).all(|j| self.cols[i][j] == T::of(if i == j { 1.0 } else { 0.0 })))
    }

    /// `(transpose(m) * vec4f(v, 0.0)).xyz`.
    pub(crate) fn transpose_mul(&self, v: V3<T>) -> V3<T> {
        let dot = |col: &[T; 4]| col[0] * v.x + col[1] * v.y + col[2] * v.z + col[3] * c(0.0);
        V3::new(dot(&self.cols[0]), dot(&self.cols[1]), dot(&self.cols[2]))
    }
}
