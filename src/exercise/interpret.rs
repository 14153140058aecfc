//! The student's function run on the CPU, from the module naga parsed (labs.md §13): the repair
//! search tries hundreds of edited files, and compiling each into a GPU pipeline would take
//! minutes on lavapipe, while walking naga's IR takes microseconds. Only what a lighting
//! function uses is here (scalars, vectors, structs and arrays of them, the math builtins,
//! `if`, loops, `switch`, helper calls); anything else is an error, and an edit that needs it
//! is not a candidate. The GPU has the last word: the repair found here is run again there.

use bevy::math::{Vec2, Vec3};
use naga::{
    BinaryOperator as Bin, Expression as E, Handle, Literal, MathFunction as M, Module, ScalarKind,
    Statement as S, TypeInner,
};

use super::probe::ProbeInput;

/// Why a function could not be run here.
#[derive(Clone, Debug, PartialEq)]
pub struct Unsupported(pub String);

type Run<T> = Result<T, Unsupported>;

fn unsupported<T>(what: impl std::fmt::Debug) -> Run<T> {
    Err(Unsupported(format!("{what:?}")))
}

/// Whether any function of `module` takes a derivative (`dpdx`, `dpdy`, `fwidth`).
pub fn takes_derivatives(module: &Module) -> bool {
    let functions = module.functions.iter().map(|(_, f)| f);
    let mut expressions = functions.flat_map(|f| f.expressions.iter().map(|(_, e)| e));
    expressions.any(|e| matches!(e, E::Derivative { .. }))
}

/// A value of the function: a scalar, a list (a vector's components, a struct's members, an
/// array's elements) or a pointer into a local variable.
#[derive(Clone, Debug, PartialEq)]
enum Value {
    F(f32),
    I(i32),
    U(u32),
    B(bool),
    List(Vec<Value>),
    Pointer(usize, Vec<u32>),
}

impl Value {
    fn f(&self) -> Run<f32> {
        match self {
            Value::F(x) => Ok(*x),
            other => unsupported(other),
        }
    }

    fn list(&self) -> Run<&[Value]> {
        match self {
            Value::List(items) => Ok(items),
            other => unsupported(other),
        }
    }

    fn vec3(v: Vec3) -> Value {
        Value::List(vec![Value::F(v.x), Value::F(v.y), Value::F(v.z)])
    }

    fn vec2(v: Vec2) -> Value {
        Value::List(vec![Value::F(v.x), Value::F(v.y)])
    }

    /// `self` with `f` applied to each scalar (each component of a vector).
    fn map(&self, f: &dyn Fn(&Value) -> Run<Value>) -> Run<Value> {
        match self {
            Value::List(items) => Ok(Value::List(
                items.iter().map(|v| v.map(f)).collect::<Run<_>>()?,
            )),
            scalar => f(scalar),
        }
    }

    fn map_f(&self, f: &dyn Fn(f32) -> f32) -> Run<Value> {
        self.map(&|v| Ok(Value::F(f(v.f()?))))
    }
}

/// `f` applied component by component to `a` and `b`, a scalar beside a vector standing for
/// each of its components (as WGSL's `v * s`).
fn zip(a: &Value, b: &Value, f: &dyn Fn(&Value, &Value) -> Run<Value>) -> Run<Value> {
    match (a, b) {
        (Value::List(x), Value::List(y)) if x.len() == y.len() => Ok(Value::List(
            x.iter()
                .zip(y)
                .map(|(x, y)| zip(x, y, f))
                .collect::<Run<_>>()?,
        )),
        (Value::List(x), s) => Ok(Value::List(
            x.iter().map(|x| zip(x, s, f)).collect::<Run<_>>()?,
        )),
        (s, Value::List(y)) => Ok(Value::List(
            y.iter().map(|y| zip(s, y, f)).collect::<Run<_>>()?,
        )),
        (x, y) => f(x, y),
    }
}

/// `f` of three scalars, or component by component where any is a vector (a scalar standing
/// for each component: `mix(a, b, t)`).
fn zip3(a: &Value, b: &Value, c: &Value, f: &dyn Fn(f32, f32, f32) -> f32) -> Run<Value> {
    let vectors: Vec<&Value> = [a, b, c]
        .into_iter()
        .filter(|v| matches!(v, Value::List(_)))
        .collect();
    let Some(first) = vectors.first() else {
        return Ok(Value::F(f(a.f()?, b.f()?, c.f()?)));
    };
    let n = first.list()?.len();
    let at = |v: &Value, i: usize| -> Run<f32> {
        match v {
            Value::List(items) if items.len() == n => items[i].f(),
            Value::List(_) => unsupported(v),
            scalar => scalar.f(),
        }
    };
    let items = (0..n)
        .map(|i| Ok(Value::F(f(at(a, i)?, at(b, i)?, at(c, i)?))))
        .collect::<Run<_>>()?;
    Ok(Value::List(items))
}

fn floats(v: &Value) -> Run<Vec<f32>> {
    match v {
        Value::List(items) => items.iter().map(Value::f).collect(),
        scalar => Ok(vec![scalar.f()?]),
    }
}

fn from_floats(v: Vec<f32>) -> Value {
    Value::List(v.into_iter().map(Value::F).collect())
}

fn dot(a: &Value, b: &Value) -> Run<f32> {
    let (a, b) = (floats(a)?, floats(b)?);
    Ok(a.iter().zip(&b).map(|(x, y)| x * y).sum())
}

/// The GPU's `pow`: `exp2(y · log2(x))`, so a negative base is not a number.
fn gpu_pow(x: f32, y: f32) -> f32 {
    if x < 0.0 || (x == 0.0 && y <= 0.0) {
        f32::NAN
    } else {
        x.powf(y)
    }
}

/// The most statements and expressions one call may run: a loop that does not end is an error.
const MAX_STEPS: u32 = 200_000;

/// What a block did.
enum Flow {
    Next,
    Break,
    Continue,
    Return(Option<Value>),
}

/// One call's state: its expressions' values and its locals.
struct Frame<'f> {
    function: &'f naga::Function,
    arguments: Vec<Value>,
    values: Vec<Option<Value>>,
    locals: Vec<Value>,
}

/// Each `let` of a function by name, with the numbers it held (a scalar's one, a vector's
/// components).
pub type Lets = Vec<(String, Vec<f32>)>;

/// Runs functions of one validated module.
pub struct Interpreter<'m> {
    module: &'m Module,
    steps: std::cell::Cell<u32>,
}

impl<'m> Interpreter<'m> {
    /// The interpreter of `module` (parsed and validated by naga).
    pub fn new(module: &'m Module) -> Self {
        Self {
            module,
            steps: std::cell::Cell::new(0),
        }
    }

    /// Calls the function named `name` with the contract's three arguments made of `input`;
    /// its result as a colour.
    pub fn shade(&self, name: &str, input: &ProbeInput) -> Run<Vec3> {
        self.shade_with_lets(name, input).map(|(color, _)| color)
    }

    /// [`Self::shade`], and the value each `let` of the function named `name` held (its
    /// numbers: a scalar's one, a vector's components), by name.
    pub fn shade_with_lets(&self, name: &str, input: &ProbeInput) -> Run<(Vec3, Lets)> {
        let (handle, function) = self
            .module
            .functions
            .iter()
            .find(|(_, f)| f.name.as_deref() == Some(name))
            .ok_or_else(|| Unsupported(format!("no function {name}")))?;
        let arguments = function
            .arguments
            .iter()
            .map(|a| self.contract_argument(a.ty, input))
            .collect::<Run<Vec<_>>>()?;
        self.steps.set(0);
        let mut lets = Vec::new();
        let result = self.call_keeping(handle, arguments, Some(&mut lets))?;
        let v = floats(&result.ok_or_else(|| Unsupported("no result".into()))?)?;
        match v[..] {
            [x, y, z] => Ok((Vec3::new(x, y, z), lets)),
            _ => unsupported(v),
        }
    }

    /// `Fragment`, `Light` or `Material` of `input`, its members by name.
    fn contract_argument(&self, ty: Handle<naga::Type>, input: &ProbeInput) -> Run<Value> {
        let (f, l, m) = (&input.fragment, &input.light, &input.material);
        let TypeInner::Struct { members, .. } = &self.module.types[ty].inner else {
            return unsupported("an argument that is not a struct");
        };
        let member = |name: &str| -> Run<Value> {
            Ok(match name {
                "position" if self.type_named(ty, "Fragment") => Value::vec3(f.position),
                "normal" => Value::vec3(f.normal),
                "view_position" => Value::vec3(f.view_position),
                "uv" => Value::vec2(f.uv),
                "position" => Value::vec3(l.position),
                "color" if self.type_named(ty, "Light") => Value::vec3(l.color),
                "ambient" => Value::vec3(l.ambient),
                "direction" => Value::vec3(l.direction),
                "cos_inner" => Value::F(l.cos_inner),
                "cos_outer" => Value::F(l.cos_outer),
                "color" => Value::vec3(m.color),
                "ka" => Value::F(m.ka),
                "kd" => Value::F(m.kd),
                "ks" => Value::F(m.ks),
                "shininess" => Value::F(m.shininess),
                other => return unsupported(other),
            })
        };
        let values = members
            .iter()
            .map(|m| member(m.name.as_deref().unwrap_or_default()))
            .collect::<Run<_>>()?;
        Ok(Value::List(values))
    }

    fn type_named(&self, ty: Handle<naga::Type>, name: &str) -> bool {
        self.module.types[ty].name.as_deref() == Some(name)
    }

    fn step(&self) -> Run<()> {
        let steps = self.steps.get() + 1;
        self.steps.set(steps);
        if steps > MAX_STEPS {
            return unsupported("too many steps");
        }
        Ok(())
    }

    fn call(&self, handle: Handle<naga::Function>, arguments: Vec<Value>) -> Run<Option<Value>> {
        self.call_keeping(handle, arguments, None)
    }

    /// Calls a function; `lets` gets the numbers its `let`s held.
    fn call_keeping(
        &self,
        handle: Handle<naga::Function>,
        arguments: Vec<Value>,
        lets: Option<&mut Lets>,
    ) -> Run<Option<Value>> {
        let function = &self.module.functions[handle];
        let mut frame = Frame {
            function,
            arguments,
            values: vec![None; function.expressions.len()],
            locals: Vec::with_capacity(function.local_variables.len()),
        };
        for (_, local) in function.local_variables.iter() {
            let value = match local.init {
                Some(init) => self.eval(&mut frame, init)?,
                None => self.zero(local.ty)?,
            };
            frame.locals.push(value);
        }
        let flow = self.block(&mut frame, &function.body)?;
        if let Some(lets) = lets {
            for (h, name) in function.named_expressions.iter() {
                if let Some(Ok(numbers)) = frame.values[h.index()].as_ref().map(floats) {
                    lets.push((name.clone(), numbers));
                }
            }
        }
        match flow {
            Flow::Return(value) => Ok(value),
            _ => Ok(None),
        }
    }

    fn block(&self, frame: &mut Frame, block: &naga::Block) -> Run<Flow> {
        for statement in block.iter() {
            self.step()?;
            let flow = self.statement(frame, statement)?;
            if !matches!(flow, Flow::Next) {
                return Ok(flow);
            }
        }
        Ok(Flow::Next)
    }

    fn statement(&self, frame: &mut Frame, statement: &S) -> Run<Flow> {
        match statement {
            S::Emit(range) => {
                for h in range.clone() {
                    let value = self.compute(frame, h)?;
                    frame.values[h.index()] = Some(value);
                }
            }
            S::Block(block) => return self.block(frame, block),
            S::If {
                condition,
                accept,
                reject,
            } => {
                let taken = self.eval(frame, *condition)? == Value::B(true);
                return self.block(frame, if taken { accept } else { reject });
            }
            S::Switch { selector, cases } => return self.switch(frame, *selector, cases),
            S::Loop {
                body,
                continuing,
                break_if,
            } => return self.repeat(frame, body, continuing, *break_if),
            S::Break => return Ok(Flow::Break),
            S::Continue => return Ok(Flow::Continue),
            S::Return { value } => {
                let value = value.map(|v| self.eval(frame, v)).transpose()?;
                return Ok(Flow::Return(value));
            }
            S::Store { pointer, value } => {
                let value = self.eval(frame, *value)?;
                let Value::Pointer(local, path) = self.eval(frame, *pointer)? else {
                    return unsupported("a store through a non-local pointer");
                };
                let mut slot = &mut frame.locals[local];
                for index in path {
                    let Value::List(items) = slot else {
                        return unsupported("a store into a scalar");
                    };
                    slot = items
                        .get_mut(index as usize)
                        .ok_or_else(|| Unsupported("an index out of range".into()))?;
                }
                *slot = value;
            }
            S::Call {
                function,
                arguments,
                result,
            } => {
                let arguments = arguments
                    .iter()
                    .map(|a| self.eval(frame, *a))
                    .collect::<Run<Vec<_>>>()?;
                let value = self.call(*function, arguments)?;
                if let (Some(result), Some(value)) = (result, value) {
                    frame.values[result.index()] = Some(value);
                }
            }
            other => return unsupported(other),
        }
        Ok(Flow::Next)
    }

    fn switch(
        &self,
        frame: &mut Frame,
        selector: Handle<E>,
        cases: &[naga::SwitchCase],
    ) -> Run<Flow> {
        let selected = self.eval(frame, selector)?;
        let matches = |value: &naga::SwitchValue| match (value, &selected) {
            (naga::SwitchValue::I32(a), Value::I(b)) => a == b,
            (naga::SwitchValue::U32(a), Value::U(b)) => a == b,
            (naga::SwitchValue::Default, _) => true,
            _ => false,
        };
        let first = cases
            .iter()
            .position(|c| matches(&c.value) && c.value != naga::SwitchValue::Default)
            .or_else(|| cases.iter().position(|c| matches(&c.value)));
        let Some(first) = first else {
            return Ok(Flow::Next);
        };
        for case in &cases[first..] {
            match self.block(frame, &case.body)? {
                Flow::Next if case.fall_through => continue,
                Flow::Next | Flow::Break => return Ok(Flow::Next),
                other => return Ok(other),
            }
        }
        Ok(Flow::Next)
    }

    fn repeat(
        &self,
        frame: &mut Frame,
        body: &naga::Block,
        continuing: &naga::Block,
        break_if: Option<Handle<E>>,
    ) -> Run<Flow> {
        loop {
            self.step()?;
            match self.block(frame, body)? {
                Flow::Break => return Ok(Flow::Next),
                Flow::Return(value) => return Ok(Flow::Return(value)),
                Flow::Next | Flow::Continue => {}
            }
            if let Flow::Return(value) = self.block(frame, continuing)? {
                return Ok(Flow::Return(value));
            }
            if let Some(condition) = break_if
                && self.eval(frame, condition)? == Value::B(true)
            {
                return Ok(Flow::Next);
            }
        }
    }

    /// The value of `h`: computed when its `Emit` ran, or now for what is never emitted
    /// (literals, constants, arguments, locals' pointers).
    fn eval(&self, frame: &mut Frame, h: Handle<E>) -> Run<Value> {
        if let Some(value) = &frame.values[h.index()] {
            return Ok(value.clone());
        }
        let value = self.compute(frame, h)?;
        frame.values[h.index()] = Some(value.clone());
        Ok(value)
    }

    fn compute(&self, frame: &mut Frame, h: Handle<E>) -> Run<Value> {
        self.step()?;
        let function = frame.function;
        let expression = &function.expressions[h];
        Ok(match expression {
            E::Literal(literal) => literal_value(literal)?,
            E::Constant(c) => self.global(self.module.constants[*c].init)?,
            E::ZeroValue(ty) => self.zero(*ty)?,
            E::Compose { ty, components } => {
                let parts = components
                    .iter()
                    .map(|c| self.eval(frame, *c))
                    .collect::<Run<Vec<_>>>()?;
                self.compose(*ty, parts)
            }
            E::Access { base, index } => {
                let base = self.eval(frame, *base)?;
                let index = match self.eval(frame, *index)? {
                    Value::I(i) if i >= 0 => i as u32,
                    Value::U(u) => u,
                    other => return unsupported(other),
                };
                access(base, index)?
            }
            E::AccessIndex { base, index } => access(self.eval(frame, *base)?, *index)?,
            E::Splat { size, value } => {
                Value::List(vec![self.eval(frame, *value)?; *size as usize])
            }
            E::Swizzle {
                size,
                vector,
                pattern,
            } => {
                let vector = self.eval(frame, *vector)?;
                let items = vector.list()?;
                Value::List(
                    pattern[..*size as usize]
                        .iter()
                        .map(|c| items[*c as usize].clone())
                        .collect(),
                )
            }
            E::FunctionArgument(i) => frame.arguments[*i as usize].clone(),
            E::LocalVariable(local) => Value::Pointer(local.index(), Vec::new()),
            E::Load { pointer } => {
                let Value::Pointer(local, path) = self.eval(frame, *pointer)? else {
                    return unsupported("a load through a non-local pointer");
                };
                path.iter()
                    .try_fold(frame.locals[local].clone(), |v, i| access(v, *i))?
            }
            E::Unary { op, expr } => unary(*op, &self.eval(frame, *expr)?)?,
            E::Binary { op, left, right } => {
                binary(*op, &self.eval(frame, *left)?, &self.eval(frame, *right)?)?
            }
            E::Select {
                condition,
                accept,
                reject,
            } => {
                let condition = self.eval(frame, *condition)?;
                let (accept, reject) = (self.eval(frame, *accept)?, self.eval(frame, *reject)?);
                zip3_select(&condition, &accept, &reject)?
            }
            E::Relational { fun, argument } => relational(*fun, &self.eval(frame, *argument)?)?,
            E::Math {
                fun,
                arg,
                arg1,
                arg2,
                arg3: _,
            } => {
                let a = self.eval(frame, *arg)?;
                let b = arg1.map(|x| self.eval(frame, x)).transpose()?;
                let c = arg2.map(|x| self.eval(frame, x)).transpose()?;
                math(*fun, &a, b.as_ref(), c.as_ref())?
            }
            E::As {
                expr,
                kind,
                convert,
            } => {
                let value = self.eval(frame, *expr)?;
                value.map(&|v| cast(v, *kind, convert.is_some()))?
            }
            // A probe's inputs are the same at every pixel of its quad: nothing changes from
            // one pixel to the next.
            E::Derivative { expr, .. } => self.eval(frame, *expr)?.map_f(&|_| 0.0)?,
            E::CallResult(_) => return unsupported("a call's result before the call"),
            other => return unsupported(other),
        })
    }

    /// A module-scope constant's value.
    fn global(&self, h: Handle<E>) -> Run<Value> {
        Ok(match &self.module.global_expressions[h] {
            E::Literal(literal) => literal_value(literal)?,
            E::Constant(c) => self.global(self.module.constants[*c].init)?,
            E::ZeroValue(ty) => self.zero(*ty)?,
            E::Compose { ty, components } => {
                let parts = components
                    .iter()
                    .map(|c| self.global(*c))
                    .collect::<Run<Vec<_>>>()?;
                self.compose(*ty, parts)
            }
            E::Splat { size, value } => Value::List(vec![self.global(*value)?; *size as usize]),
            other => return unsupported(other),
        })
    }

    /// A vector's components flattened (`vec3(v.xy, 1.0)`); a struct's or array's as given.
    fn compose(&self, ty: Handle<naga::Type>, parts: Vec<Value>) -> Value {
        if let TypeInner::Vector { .. } = self.module.types[ty].inner {
            let mut flat = Vec::new();
            for part in parts {
                match part {
                    Value::List(items) => flat.extend(items),
                    scalar => flat.push(scalar),
                }
            }
            return Value::List(flat);
        }
        Value::List(parts)
    }

    fn zero(&self, ty: Handle<naga::Type>) -> Run<Value> {
        let scalar = |s: naga::Scalar| -> Run<Value> {
            Ok(match s.kind {
                ScalarKind::Float | ScalarKind::AbstractFloat => Value::F(0.0),
                ScalarKind::Sint | ScalarKind::AbstractInt => Value::I(0),
                ScalarKind::Uint => Value::U(0),
                ScalarKind::Bool => Value::B(false),
            })
        };
        Ok(match &self.module.types[ty].inner {
            TypeInner::Scalar(s) => scalar(*s)?,
            TypeInner::Vector { size, scalar: s } => Value::List(vec![scalar(*s)?; *size as usize]),
            TypeInner::Struct { members, .. } => Value::List(
                members
                    .iter()
                    .map(|m| self.zero(m.ty))
                    .collect::<Run<_>>()?,
            ),
            TypeInner::Array {
                base,
                size: naga::ArraySize::Constant(n),
                ..
            } => Value::List(vec![self.zero(*base)?; n.get() as usize]),
            other => return unsupported(other),
        })
    }
}

fn literal_value(literal: &Literal) -> Run<Value> {
    Ok(match *literal {
        Literal::F32(x) => Value::F(x),
        Literal::AbstractFloat(x) | Literal::F64(x) => Value::F(x as f32),
        Literal::I32(x) => Value::I(x),
        Literal::AbstractInt(x) | Literal::I64(x) => Value::I(x as i32),
        Literal::U32(x) => Value::U(x),
        Literal::U64(x) => Value::U(x as u32),
        Literal::Bool(x) => Value::B(x),
        other => return unsupported(other),
    })
}

fn access(base: Value, index: u32) -> Run<Value> {
    match base {
        Value::Pointer(local, mut path) => {
            path.push(index);
            Ok(Value::Pointer(local, path))
        }
        Value::List(items) => items
            .get(index as usize)
            .cloned()
            .ok_or_else(|| Unsupported("an index out of range".into())),
        other => unsupported(other),
    }
}

fn unary(op: naga::UnaryOperator, v: &Value) -> Run<Value> {
    v.map(&|v| {
        Ok(match (op, v) {
            (naga::UnaryOperator::Negate, Value::F(x)) => Value::F(-x),
            (naga::UnaryOperator::Negate, Value::I(x)) => Value::I(x.wrapping_neg()),
            (naga::UnaryOperator::LogicalNot, Value::B(x)) => Value::B(!x),
            (naga::UnaryOperator::BitwiseNot, Value::I(x)) => Value::I(!x),
            (naga::UnaryOperator::BitwiseNot, Value::U(x)) => Value::U(!x),
            _ => return unsupported(op),
        })
    })
}

fn binary(op: Bin, a: &Value, b: &Value) -> Run<Value> {
    if matches!((a, b), (Value::List(_), Value::List(_)))
        && matches!(op, Bin::Equal | Bin::NotEqual)
        && a.list()?.len() != b.list()?.len()
    {
        return unsupported("vectors of two sizes");
    }
    zip(a, b, &|a, b| {
        Ok(match (a, b) {
            (Value::F(x), Value::F(y)) => float_op(op, *x, *y)?,
            (Value::I(x), Value::I(y)) => int_op(op, i64::from(*x), i64::from(*y), false)?,
            (Value::U(x), Value::U(y)) => int_op(op, i64::from(*x), i64::from(*y), true)?,
            (Value::B(x), Value::B(y)) => Value::B(match op {
                Bin::LogicalAnd | Bin::And => *x && *y,
                Bin::LogicalOr | Bin::InclusiveOr => *x || *y,
                Bin::Equal => x == y,
                Bin::NotEqual | Bin::ExclusiveOr => x != y,
                _ => return unsupported(op),
            }),
            _ => return unsupported((op, a, b)),
        })
    })
}

fn float_op(op: Bin, x: f32, y: f32) -> Run<Value> {
    Ok(match op {
        Bin::Add => Value::F(x + y),
        Bin::Subtract => Value::F(x - y),
        Bin::Multiply => Value::F(x * y),
        Bin::Divide => Value::F(x / y),
        Bin::Modulo => Value::F(x - y * (x / y).trunc()),
        _ => return compare(op, x, y),
    })
}

fn int_op(op: Bin, x: i64, y: i64, unsigned: bool) -> Run<Value> {
    let wrap = |v: i64| {
        if unsigned {
            Value::U(v as u32)
        } else {
            Value::I(v as i32)
        }
    };
    Ok(match op {
        Bin::Add => wrap(x + y),
        Bin::Subtract => wrap(x - y),
        Bin::Multiply => wrap(x.wrapping_mul(y)),
        // WGSL: a division by zero is the dividend.
        Bin::Divide => wrap(if y == 0 { x } else { x / y }),
        Bin::Modulo => wrap(if y == 0 { 0 } else { x % y }),
        Bin::And => wrap(x & y),
        Bin::InclusiveOr => wrap(x | y),
        Bin::ExclusiveOr => wrap(x ^ y),
        _ => return compare(op, x, y),
    })
}

/// A comparison of two numbers of one kind.
fn compare<T: PartialOrd>(op: Bin, x: T, y: T) -> Run<Value> {
    Ok(Value::B(match op {
        Bin::Equal => x == y,
        Bin::NotEqual => x != y,
        Bin::Less => x < y,
        Bin::LessEqual => x <= y,
        Bin::Greater => x > y,
        Bin::GreaterEqual => x >= y,
        _ => return unsupported(op),
    }))
}

fn zip3_select(condition: &Value, accept: &Value, reject: &Value) -> Run<Value> {
    match condition {
        Value::B(true) => Ok(accept.clone()),
        Value::B(false) => Ok(reject.clone()),
        Value::List(flags) => Ok(Value::List(
            flags
                .iter()
                .enumerate()
                .map(|(i, flag)| {
                    let pick = if *flag == Value::B(true) {
                        accept
                    } else {
                        reject
                    };
                    pick.list().map(|items| items[i].clone())
                })
                .collect::<Run<_>>()?,
        )),
        other => unsupported(other),
    }
}

fn relational(fun: naga::RelationalFunction, v: &Value) -> Run<Value> {
    use naga::RelationalFunction as R;
    let flags = |v: &Value| -> Run<Vec<bool>> {
        match v {
            Value::List(items) => items.iter().map(|i| Ok(*i == Value::B(true))).collect(),
            Value::B(b) => Ok(vec![*b]),
            other => unsupported(other),
        }
    };
    Ok(match fun {
        R::All => Value::B(flags(v)?.iter().all(|b| *b)),
        R::Any => Value::B(flags(v)?.iter().any(|b| *b)),
        R::IsNan => v.map(&|x| Ok(Value::B(x.f()?.is_nan())))?,
        R::IsInf => v.map(&|x| Ok(Value::B(x.f()?.is_infinite())))?,
    })
}

fn math(fun: M, a: &Value, b: Option<&Value>, c: Option<&Value>) -> Run<Value> {
    let b = || b.ok_or_else(|| Unsupported(format!("{fun:?} without its second argument")));
    let c = || c.ok_or_else(|| Unsupported(format!("{fun:?} without its third argument")));
    let pair = |f: &dyn Fn(f32, f32) -> f32| zip(a, b()?, &|x, y| Ok(Value::F(f(x.f()?, y.f()?))));
    Ok(match fun {
        M::Abs => a.map(&|v| {
            Ok(match v {
                Value::I(x) => Value::I(x.wrapping_abs()),
                other => Value::F(other.f()?.abs()),
            })
        })?,
        M::Min | M::Max => zip(a, b()?, &|x, y| {
            let less = match (x, y) {
                (Value::F(p), Value::F(q)) => p < q,
                (Value::I(p), Value::I(q)) => p < q,
                (Value::U(p), Value::U(q)) => p < q,
                _ => return unsupported(fun),
            };
            Ok(if less == (fun == M::Min) { x } else { y }.clone())
        })?,
        M::Clamp => math(
            M::Min,
            &math(M::Max, a, Some(b()?), None)?,
            Some(c()?),
            None,
        )?,
        M::Saturate => a.map_f(&|x| x.clamp(0.0, 1.0))?,
        M::Cos => a.map_f(&f32::cos)?,
        M::Sin => a.map_f(&f32::sin)?,
        M::Tan => a.map_f(&f32::tan)?,
        M::Cosh => a.map_f(&f32::cosh)?,
        M::Sinh => a.map_f(&f32::sinh)?,
        M::Tanh => a.map_f(&f32::tanh)?,
        M::Acos => a.map_f(&f32::acos)?,
        M::Asin => a.map_f(&f32::asin)?,
        M::Atan => a.map_f(&f32::atan)?,
        M::Atan2 => pair(&f32::atan2)?,
        M::Radians => a.map_f(&f32::to_radians)?,
        M::Degrees => a.map_f(&f32::to_degrees)?,
        M::Ceil => a.map_f(&f32::ceil)?,
        M::Floor => a.map_f(&f32::floor)?,
        M::Round => a.map_f(&f32::round_ties_even)?,
        M::Fract => a.map_f(&|x| x - x.floor())?,
        M::Trunc => a.map_f(&f32::trunc)?,
        M::Exp => a.map_f(&f32::exp)?,
        M::Exp2 => a.map_f(&f32::exp2)?,
        M::Log => a.map_f(&f32::ln)?,
        M::Log2 => a.map_f(&f32::log2)?,
        M::Pow => pair(&gpu_pow)?,
        M::Sqrt => a.map_f(&f32::sqrt)?,
        M::InverseSqrt => a.map_f(&|x| 1.0 / x.sqrt())?,
        M::Sign => a.map(&|v| {
            Ok(match v {
                Value::I(x) => Value::I(x.signum()),
                other => {
                    let x = other.f()?;
                    Value::F(if x > 0.0 {
                        1.0
                    } else if x < 0.0 {
                        -1.0
                    } else {
                        0.0
                    })
                }
            })
        })?,
        M::Step => pair(&|edge, x| if x >= edge { 1.0 } else { 0.0 })?,
        M::SmoothStep => zip3(a, b()?, c()?, &|e0, e1, x| {
            let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
            t * t * (3.0 - 2.0 * t)
        })?,
        M::Mix => zip3(a, b()?, c()?, &|x, y, t| x * (1.0 - t) + y * t)?,
        M::Fma => zip3(a, b()?, c()?, &|x, y, z| x * y + z)?,
        M::Dot => Value::F(dot(a, b()?)?),
        M::Length => Value::F(dot(a, a)?.sqrt()),
        M::Distance => {
            let d = binary(Bin::Subtract, a, b()?)?;
            Value::F(dot(&d, &d)?.sqrt())
        }
        M::Normalize => {
            let length = dot(a, a)?.sqrt();
            a.map_f(&|x| x / length)?
        }
        M::Cross => {
            let (p, q) = (floats(a)?, floats(b()?)?);
            if p.len() != 3 || q.len() != 3 {
                return unsupported(fun);
            }
            let v = Vec3::from_slice(&p).cross(Vec3::from_slice(&q));
            from_floats(v.to_array().to_vec())
        }
        M::Reflect => {
            // e1 − 2·dot(e2, e1)·e2
            let (i, n) = (a, b()?);
            let k = 2.0 * dot(n, i)?;
            zip(i, n, &|x, y| Ok(Value::F(x.f()? - k * y.f()?)))?
        }
        M::FaceForward => {
            if dot(b()?, c()?)? < 0.0 {
                a.clone()
            } else {
                a.map_f(&|x| -x)?
            }
        }
        other => return unsupported(other),
    })
}

fn cast(v: &Value, kind: ScalarKind, convert: bool) -> Run<Value> {
    Ok(match (v, kind, convert) {
        (Value::F(x), ScalarKind::Float, _) => Value::F(*x),
        (Value::I(x), ScalarKind::Float, true) => Value::F(*x as f32),
        (Value::U(x), ScalarKind::Float, true) => Value::F(*x as f32),
        (Value::B(x), ScalarKind::Float, true) => Value::F(f32::from(u8::from(*x))),
        (Value::F(x), ScalarKind::Sint, true) => Value::I(*x as i32),
        (Value::U(x), ScalarKind::Sint, _) => Value::I(*x as i32),
        (Value::I(x), ScalarKind::Sint, _) => Value::I(*x),
        (Value::B(x), ScalarKind::Sint, true) => Value::I(i32::from(*x)),
        (Value::F(x), ScalarKind::Uint, true) => Value::U(x.max(0.0) as u32),
        (Value::I(x), ScalarKind::Uint, _) => Value::U(*x as u32),
        (Value::U(x), ScalarKind::Uint, _) => Value::U(*x),
        (Value::B(x), ScalarKind::Uint, true) => Value::U(u32::from(*x)),
        (Value::F(x), ScalarKind::Uint, false) => Value::U(x.to_bits()),
        (Value::U(x), ScalarKind::Float, false) => Value::F(f32::from_bits(*x)),
        (Value::I(x), ScalarKind::Float, false) => Value::F(f32::from_bits(*x as u32)),
        (Value::F(x), ScalarKind::Bool, true) => Value::B(*x != 0.0),
        (Value::I(x), ScalarKind::Bool, true) => Value::B(*x != 0),
        (Value::U(x), ScalarKind::Bool, true) => Value::B(*x != 0),
        (Value::B(x), ScalarKind::Bool, _) => Value::B(*x),
        other => return unsupported(other),
    })
}
