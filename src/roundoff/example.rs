//! Example 1.3 of the notes: x^{n+1} = x^n + u dt with x and u of order
//! one, in the chosen arithmetic, next to the exact x^0 + n u dt.

use super::Arithmetic;

pub trait FreeFlight {
    /// One update: (x before, the increment u dt as rounded, x after).
    fn step(&mut self) -> (f64, f64, f64);
    /// The exact position after n updates of the rounded u dt.
    fn exact(&self, n: u64) -> f64;
}

pub struct Flight<A: Arithmetic> {
    a: A,
    x: A::Num,
    inc: A::Num,
    carry: A::Num,
    kahan: bool,
    x0: f64,
}

impl<A: Arithmetic> Flight<A> {
    pub fn new(a: A, x0: f64, u: f64, dt: f64, kahan: bool) -> Self {
        let inc = a.mul(a.nearest(u), a.nearest(dt));
        let x = a.nearest(x0);
        Flight {
            a,
            x,
            inc,
            carry: a.nearest(0.0),
            kahan,
            x0: a.to_f64(x),
        }
    }
}

impl<A: Arithmetic> FreeFlight for Flight<A> {
    fn step(&mut self) -> (f64, f64, f64) {
        let a = self.a;
        let before = a.to_f64(self.x);
        if self.kahan {
            let y = a.sub(self.inc, self.carry);
            let t = a.add(self.x, y);
            self.carry = a.sub(a.sub(t, self.x), y);
            self.x = t;
        } else {
            self.x = a.add(self.x, self.inc);
        }
        (before, a.to_f64(self.inc), a.to_f64(self.x))
    }

    fn exact(&self, n: u64) -> f64 {
        self.x0 + n as f64 * self.a.to_f64(self.inc)
    }
}
