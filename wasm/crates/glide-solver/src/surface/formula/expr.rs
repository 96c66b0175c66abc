//! Expression trees of formula surfaces and their compiled form: a postfix program with the
//! parameters and every constant subexpression folded in, evaluated on [`Dual2`] numbers with
//! a small stack (no allocation for the usual depths), so a jet costs about one pass per
//! coordinate.

use super::dual::Dual2;

/// The functions of the expression language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Sqrt,
}

impl Func {
    /// The names, in the order surfaces.md lists them.
    pub const NAMES: [&'static str; 12] = [
        "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "exp", "log", "sqrt",
    ];
    const ALL: [Func; 12] = [
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Asin,
        Func::Acos,
        Func::Atan,
        Func::Sinh,
        Func::Cosh,
        Func::Tanh,
        Func::Exp,
        Func::Log,
        Func::Sqrt,
    ];

    pub fn from_name(name: &str) -> Option<Func> {
        Func::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| Func::ALL[i])
    }

    #[inline]
    fn apply(self, x: Dual2) -> Dual2 {
        match self {
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
            Func::Sinh => x.sinh(),
            Func::Cosh => x.cosh(),
            Func::Tanh => x.tanh(),
            Func::Exp => x.exp(),
            Func::Log => x.ln(),
            Func::Sqrt => x.sqrt(),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

impl BinOp {
    #[inline]
    fn apply(self, a: Dual2, b: Dual2) -> Dual2 {
        match self {
            BinOp::Add => a + b,
            BinOp::Sub => a - b,
            BinOp::Mul => a * b,
            BinOp::Div => a / b,
            BinOp::Pow => a.pow(b),
        }
    }
}

/// A parsed expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Num(f64),
    U,
    V,
    /// The parameter with this index.
    Param(usize),
    Neg(Box<Expr>),
    Bin(BinOp, Box<Expr>, Box<Expr>),
    Call(Func, Box<Expr>),
}

/// One step of a compiled program (a stack machine).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Const(f64),
    U,
    V,
    Neg,
    Bin(BinOp),
    Func(Func),
    /// `top + c`.
    AddConst(f64),
    /// `c * top`.
    MulConst(f64),
    /// `top / c`.
    DivConst(f64),
    /// `c - top`.
    ConstSub(f64),
    /// `c / top`.
    ConstDiv(f64),
    /// `top ^ c`.
    PowConst(f64),
}

/// Stack depth evaluated without a heap allocation (kept small: the stack is initialised on
/// every evaluation).
const INLINE_STACK: usize = 8;

/// An expression compiled for fast evaluation of its value and derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    ops: Vec<Op>,
    depth: usize,
}

/// Either a folded constant or code pushing one value.
enum Compiled {
    Const(f64),
    Code(Vec<Op>),
}

fn compile_expr(e: &Expr, params: &[f64]) -> Compiled {
    use Compiled::{Code, Const};
    // Constants are folded with the same arithmetic the program uses, so folding does not
    // change a result by a rounding.
    let fold1 = |x: f64, f: &dyn Fn(Dual2) -> Dual2| Const(f(Dual2::constant(x)).f);
    match e {
        Expr::Num(x) => Const(*x),
        Expr::Param(i) => Const(params[*i]),
        Expr::U => Code(vec![Op::U]),
        Expr::V => Code(vec![Op::V]),
        Expr::Neg(a) => match compile_expr(a, params) {
            Const(x) => Const(-x),
            Code(mut c) => {
                c.push(Op::Neg);
                Code(c)
            }
        },
        Expr::Call(f, a) => match compile_expr(a, params) {
            Const(x) => fold1(x, &|d| f.apply(d)),
            Code(mut c) => {
                c.push(Op::Func(*f));
                Code(c)
            }
        },
        Expr::Bin(op, a, b) => match (compile_expr(a, params), compile_expr(b, params)) {
            (Const(x), Const(y)) if *op == BinOp::Pow => Const(Dual2::constant(x).powf(y).f),
            (Const(x), Const(y)) => Const(op.apply(Dual2::constant(x), Dual2::constant(y)).f),
            (Code(mut c), Const(y)) => {
                c.push(match op {
                    BinOp::Add => Op::AddConst(y),
                    BinOp::Sub => Op::AddConst(-y),
                    BinOp::Mul => Op::MulConst(y),
                    BinOp::Div => Op::DivConst(y),
                    BinOp::Pow => Op::PowConst(y),
                });
                Code(c)
            }
            (Const(x), Code(mut c)) => {
                match op {
                    BinOp::Add => c.push(Op::AddConst(x)),
                    BinOp::Sub => c.push(Op::ConstSub(x)),
                    BinOp::Mul => c.push(Op::MulConst(x)),
                    BinOp::Div => c.push(Op::ConstDiv(x)),
                    BinOp::Pow => {
                        c.insert(0, Op::Const(x));
                        c.push(Op::Bin(BinOp::Pow));
                    }
                }
                Code(c)
            }
            (Code(mut c), Code(d)) => {
                c.extend(d);
                c.push(Op::Bin(*op));
                Code(c)
            }
        },
    }
}

impl Program {
    /// Compiles `e` with the parameter values `params` (indexed as in [`Expr::Param`]).
    pub fn compile(e: &Expr, params: &[f64]) -> Program {
        let ops = match compile_expr(e, params) {
            Compiled::Const(x) => vec![Op::Const(x)],
            Compiled::Code(c) => c,
        };
        let mut depth = 0usize;
        let mut max = 0;
        for op in &ops {
            match op {
                Op::Const(_) | Op::U | Op::V => depth += 1,
                Op::Bin(_) => depth -= 1,
                _ => {}
            }
            max = max.max(depth);
        }
        Program { ops, depth: max }
    }

    /// The value and its derivatives at `(u, v)`.
    #[inline]
    pub fn eval(&self, u: f64, v: f64) -> Dual2 {
        // Coordinates that are a variable or a constant (height fields' `x = u`) need no stack.
        if let [op] = self.ops.as_slice() {
            match *op {
                Op::U => return Dual2::var_u(u),
                Op::V => return Dual2::var_v(v),
                Op::Const(x) => return Dual2::constant(x),
                _ => {}
            }
        }
        if self.depth <= INLINE_STACK {
            let mut stack = [Dual2::default(); INLINE_STACK];
            self.run(&mut stack, u, v)
        } else {
            let mut stack = vec![Dual2::default(); self.depth];
            self.run(&mut stack, u, v)
        }
    }

    #[inline]
    fn run(&self, stack: &mut [Dual2], u: f64, v: f64) -> Dual2 {
        let mut n = 0;
        for op in &self.ops {
            match *op {
                Op::Const(x) => {
                    stack[n] = Dual2::constant(x);
                    n += 1;
                }
                Op::U => {
                    stack[n] = Dual2::var_u(u);
                    n += 1;
                }
                Op::V => {
                    stack[n] = Dual2::var_v(v);
                    n += 1;
                }
                Op::Bin(b) => {
                    n -= 1;
                    stack[n - 1] = b.apply(stack[n - 1], stack[n]);
                }
                Op::Neg => stack[n - 1] = -stack[n - 1],
                Op::Func(f) => stack[n - 1] = f.apply(stack[n - 1]),
                Op::AddConst(c) => stack[n - 1].f += c,
                Op::MulConst(c) => stack[n - 1] = stack[n - 1].scale(c),
                Op::DivConst(c) => {
                    let x = &mut stack[n - 1];
                    *x = Dual2 {
                        f: x.f / c,
                        u: x.u / c,
                        v: x.v / c,
                        uu: x.uu / c,
                        uv: x.uv / c,
                        vv: x.vv / c,
                    };
                }
                Op::ConstSub(c) => {
                    let x = -stack[n - 1];
                    stack[n - 1] = Dual2 { f: c + x.f, ..x };
                }
                Op::ConstDiv(c) => stack[n - 1] = stack[n - 1].recip().scale(c),
                Op::PowConst(c) => stack[n - 1] = stack[n - 1].powf(c),
            }
        }
        stack[0]
    }
}

#[cfg(test)]
mod tests {
    use super::super::parse::parse;
    use super::*;

    fn program(text: &str, names: &[&str], values: &[f64]) -> Program {
        let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        Program::compile(&parse(text, &names).unwrap(), values)
    }

    #[test]
    fn constants_and_parameters_are_folded() {
        let p = program("a*sin(k*u)*cos(k*v) + 2*pi", &["a", "k"], &[0.3, 1.2]);
        assert!(!p.ops.iter().any(|o| matches!(o, Op::Const(_))));
        assert_eq!(
            program("2^3 + sqrt(4)", &[], &[]).ops,
            vec![Op::Const(10.0)]
        );
    }

    #[test]
    fn evaluates_value_and_derivatives() {
        let p = program("u^2*v - 3/v + 2^u", &[], &[]);
        let (u, v) = (1.5, 0.5);
        let d = p.eval(u, v);
        let ln2 = 2f64.ln();
        assert!((d.f - (u * u * v - 3.0 / v + 2f64.powf(u))).abs() < 1e-14);
        assert!((d.u - (2.0 * u * v + ln2 * 2f64.powf(u))).abs() < 1e-13);
        assert!((d.v - (u * u + 3.0 / (v * v))).abs() < 1e-13);
        assert!((d.uu - (2.0 * v + ln2 * ln2 * 2f64.powf(u))).abs() < 1e-13);
        assert!((d.uv - 2.0 * u).abs() < 1e-13);
        assert!((d.vv - (-6.0 / (v * v * v))).abs() < 1e-12);
    }

    #[test]
    fn deep_programs_use_a_heap_stack() {
        let text = format!("{}u{}", "(u+".repeat(40), ")".repeat(40));
        let p = program(&text, &[], &[]);
        assert!(p.depth > INLINE_STACK);
        assert!((p.eval(1.0, 0.0).f - 41.0).abs() < 1e-12);
    }
}
