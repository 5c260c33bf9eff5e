//! The opt-in extensions of the BS-EHSA (docs/model-notes.md, Sect. 9):
//! viscous and Coulomb friction with sticking, end stops, and a diode bridge into
//! the resistor or into a battery, integrated exactly by regimes.
//!
//! In every regime (sliding up or down or stuck; free, on a stop or leaving it;
//! bridge blocking or conducting either way) the model with its excitation is
//! the affine-linear system `xi' = M_r xi` with
//! `xi = [z, v, sin(w t), cos(w t), 1, I, y_v, a, a', a'']` (`y_v` the external
//! base velocity, whose rate is the external acceleration `a`). A step is
//! `exp(M_r h)`; each regime's boundary is a linear function `g . xi` of the
//! state, scanned on the exact solution and located by Newton's method in a
//! bisection bracket to 1e-13 s, after which the step goes on in the next regime. The energies are
//! quadratic forms `integral xi^T Q xi`, each taken with Van Loan's exponential
//! on the recurring pieces (a step, a scan), whose exponentials and Gram
//! matrices are cached. A piece that switches, and the rest of its step, are
//! taken on the solution's Taylor expansion instead (`xi(t) = sum (M t)^k xi /
//! k!`, truncated below 1e-17 of the state in the balanced norm of `M`): the
//! exit is then a scalar polynomial, and every energy the difference of the
//! regime's primitive at both ends (a quadratic form `P` with `M^T P + P M =
//! Q` less a form constant along the excitation; see `Primitive`) or,
//! where a regime has none (near a resonance, with the external input),
//! the integral of a product of two polynomials. Regimes too
//! stiff for a few expansions (a coil's `R / L` into the resistor) take
//! cached exponentials of halved lengths down to where an expansion reaches.
//!
//! With a coil inductance the current is a state of `xi` too. With the
//! power-flow efficiency model each direction of the power through the
//! gearhead and the screw is a regime of its own (its inertance and force
//! per current), left where the motor's or the screw's torque changes sign
//! against the velocity.

use super::Params;
use crate::stepper::Phase;
use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

const N: usize = 10;
const Z: usize = 0;
const V: usize = 1;
const S: usize = 2;
const C: usize = 3;
const ONE: usize = 4;
/// The coil current, a state with an inductance (else computed, and unused).
const I: usize = 5;
/// The entries before the external input's, which is zero without one: a
/// step then reads these only.
const LEAD: usize = 6;
const YV: usize = 6;
const A: usize = 7;
const A1: usize = 8;
const A2: usize = 9;

type Mat = SMatrix<f64, N, N>;
type Vec10 = SMatrix<f64, N, 1>;
type Row = SMatrix<f64, 1, N>;

/// The extensions' parameters. [`Extensions::OFF`] is the paper's model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Extensions {
    /// 0: the paper's efficiency model; 1: power flow (lossless kinematics,
    /// each efficiency applied in the direction the power flows).
    pub efficiency_model: i32,
    /// Back-driving efficiency of the ball screw (efficiency model 1).
    pub eta_b_back: f64,
    /// Back-driving efficiency of the gearhead (efficiency model 1).
    pub eta_g_back: f64,
    /// Coulomb friction at the rod, N.
    pub f_c: f64,
    /// Static friction at the rod, N (at least `f_c`).
    pub f_s: f64,
    /// Viscous friction at the rod, N s/m.
    pub c_v: f64,
    /// Free stroke either way from equilibrium, m (0: no end stops).
    pub stroke_max: f64,
    /// End-stop stiffness, N/m.
    pub k_stop: f64,
    /// End-stop damping, N s/m.
    pub c_stop: f64,
    /// Coil inductance, H (0: the current is algebraic).
    pub l_coil: f64,
    /// 0: resistor; 1: diode bridge into the resistor; 2: diode bridge into a battery.
    pub load_type: i32,
    /// Forward voltage per diode, V.
    pub v_d: f64,
    /// Battery EMF, V.
    pub v_bat: f64,
    /// Battery series resistance, Ohm.
    pub r_bat: f64,
}

impl Extensions {
    /// Everything off: the paper's linear model.
    pub const OFF: Self = Self {
        efficiency_model: 0,
        eta_b_back: 0.9,
        eta_g_back: 0.7,
        f_c: 0.0,
        f_s: 0.0,
        c_v: 0.0,
        stroke_max: 0.0,
        k_stop: 0.0,
        c_stop: 0.0,
        l_coil: 0.0,
        load_type: 0,
        v_d: 0.7,
        v_bat: 12.0,
        r_bat: 0.05,
    };

    /// Whether the model is the paper's (then the linear stepper runs).
    pub fn is_off(&self) -> bool {
        self.efficiency_model == 0
            && self.f_c == 0.0
            && self.f_s == 0.0
            && self.c_v == 0.0
            && self.stroke_max == 0.0
            && self.l_coil == 0.0
            && self.load_type == 0
    }

    /// Why these values are refused, naming the variable, if they are.
    pub fn check(&self) -> Result<(), String> {
        let non_negative = [
            ("F_c", self.f_c),
            ("F_s", self.f_s),
            ("c_v", self.c_v),
            ("stroke_max", self.stroke_max),
            ("k_stop", self.k_stop),
            ("c_stop", self.c_stop),
            ("L_coil", self.l_coil),
            ("V_d", self.v_d),
            ("V_bat", self.v_bat),
            ("R_bat", self.r_bat),
        ];
        for (name, x) in non_negative {
            if !(x >= 0.0 && x.is_finite()) {
                return Err(format!("{name} = {x} must be finite and >= 0"));
            }
        }
        for (name, x) in [("eta_b_back", self.eta_b_back), ("eta_g_back", self.eta_g_back)] {
            if !(x > 0.0 && x <= 1.0) {
                return Err(format!("{name} = {x} must be in (0, 1]"));
            }
        }
        if self.f_s < self.f_c {
            return Err(format!(
                "F_s = {} must be at least F_c = {} (static friction is not below Coulomb friction)",
                self.f_s, self.f_c
            ));
        }
        if self.stroke_max > 0.0 && self.k_stop <= 0.0 {
            return Err(format!(
                "k_stop = {} must be > 0 when stroke_max = {} sets end stops",
                self.k_stop, self.stroke_max
            ));
        }
        if !(0..=1).contains(&self.efficiency_model) {
            return Err(format!("efficiency_model = {} must be 0 or 1", self.efficiency_model));
        }
        if !(0..=2).contains(&self.load_type) {
            return Err(format!("load_type = {} must be 0, 1 or 2", self.load_type));
        }
        Ok(())
    }
}

/// Which affine-linear piece of the model holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Regime {
    /// Direction of sliding, +1 or -1; 0: stuck.
    pub slide: i8,
    /// +1 or -1: on the upper or lower stop; 0: free.
    pub stop: i8,
    /// On a stop but leaving it faster than it recovers: the stop force, which
    /// may not pull, is clipped to 0.
    pub clipped: bool,
    /// Bridge conducting with the current's sign, +1 or -1; 0: blocking.
    /// Always +1 for the plain resistor.
    pub conduct: i8,
    /// Efficiency model 1: the power through the gearhead flows toward the
    /// generator (+1) or back from the rotor (-1); 0: no power flows (stuck,
    /// or efficiency model 0).
    pub gear: i8,
    /// As `gear`, through the ball screw (+1: from the rod).
    pub screw: i8,
}

impl Regime {
    /// The fields as the bytes of one word, for the cache's keys.
    fn packed(&self) -> u64 {
        let Self {
            slide,
            stop,
            clipped,
            conduct,
            gear,
            screw,
        } = *self;
        u64::from_le_bytes([
            slide as u8,
            stop as u8,
            u8::from(clipped),
            conduct as u8,
            gear as u8,
            screw as u8,
            0,
            0,
        ])
    }

    /// The `mode` output: `slide + 2` (1 sliding down, 2 stuck, 3 sliding up),
    /// plus 10 times the stop (`stop + 2`, `+ 3` when clipped: 1 lower, 2
    /// free, 3 upper, 4 and 0 upper and lower clipped), plus 100 times
    /// `conduct + 2` (1, 3 conducting either way, 2 blocking), plus 1000
    /// times the gearhead's and 10000 times the screw's power direction
    /// (efficiency model 1: 1 toward the generator, 2 back-driven; 0 when no
    /// power flows, stuck or in efficiency model 0, so that those codes are
    /// below 1000).
    pub fn code(&self) -> i32 {
        let stop = match (self.stop, self.clipped) {
            (1, true) => 4,
            (-1, true) => 0,
            (s, _) => i32::from(s) + 2,
        };
        let power = |direction: i8| match direction {
            1 => 1,
            -1 => 2,
            _ => 0,
        };
        i32::from(self.slide)
            + 2
            + 10 * stop
            + 100 * (i32::from(self.conduct) + 2)
            + 1000 * power(self.gear)
            + 10000 * power(self.screw)
    }
}

/// Energies since the start, J.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Energies {
    pub e_in: f64,
    pub e_load: f64,
    pub e_int: f64,
    pub e_friction: f64,
    pub e_stop: f64,
    pub e_diode: f64,
    pub e_bat: f64,
}

/// The instantaneous quantities of [`ExtendedHarvester::snapshot`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snapshot {
    /// Stroke acceleration `z''`, m/s^2 (0 while stuck).
    pub acceleration: f64,
    /// Coil current, A.
    pub current: f64,
    /// EMF `k_e G z'`, V.
    pub emf: f64,
    /// Base velocity `y'` (internal sine and external), m/s.
    pub base_velocity: f64,
    /// Base acceleration `y''`, m/s^2.
    pub base_acceleration: f64,
    /// End-stop force on the rod as the regime applies it (0 free or clipped), N.
    pub f_stop: f64,
    /// [`Regime::code`].
    pub mode: i32,
}

/// The rates of the state in the current regime ([`ExtendedHarvester::rates`]):
/// `z'`, `v'`, the coil current's, and the power of each energy.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rates {
    pub velocity: f64,
    pub acceleration: f64,
    /// Of the coil current (0 without an inductance).
    pub current: f64,
    /// Of the external base velocity (the external acceleration) and of the
    /// external acceleration (its rate over the step).
    pub base_velocity: f64,
    pub base_acceleration: f64,
    /// `-F_base y'`, the base's power.
    pub input: f64,
    pub load: f64,
    pub internal: f64,
    pub friction: f64,
    pub stop: f64,
    pub diode: f64,
    pub bat: f64,
}

/// Constants of the model shared by all regimes.
#[derive(Clone, Copy, Debug)]
struct Coefficients {
    m: f64,
    /// Efficiency model 0: `m_eq`; 1: the smallest mass of the regimes
    /// (for the longest step).
    m_eq: f64,
    k: f64,
    /// EMF per stroke velocity `k_e G` (efficiency model 1: `k_e k_g / d`), V s/m.
    emf: f64,
    /// Force per current `k_t G` (efficiency model 1: the lossless
    /// `k_t k_g / d`, scaled per regime), N/A.
    force_per_current: f64,
    /// Efficiency model 1.
    power_flow: bool,
    /// The rotor's and the screw side's inertia at the stroke, lossless:
    /// `J_m k_g^2 / d^2` and `(J_g + J_b) / d^2`, kg.
    motor_inertance: f64,
    screw_inertance: f64,
    /// Gearhead and screw factors `e_g`, `e_b` (`F_t = e_b (e_g T_m k_g +
    /// ...) / d`) forward and back: `1 / eta`, `eta_back`.
    gear_factors: [f64; 2],
    screw_factors: [f64; 2],
    /// Series resistance of the conducting circuit, Ohm.
    r_circuit: f64,
    /// `1 / r_circuit`: a product per piece's energies, not a division.
    conductance: f64,
    /// Bridge threshold: 2 V_d (plus V_bat), V.
    threshold: f64,
    l_coil: f64,
    w: f64,
    amplitude: f64,
    /// [`ExtendedHarvester::max_step`].
    longest_step: f64,
}

/// The extended BS-EHSA with its state, integrated regime by regime.
#[derive(Debug, Serialize, Deserialize)]
pub struct ExtendedHarvester {
    pub params: Params,
    pub ext: Extensions,
    pub r_load: f64,
    /// External base velocity and acceleration with its two rates, held as a
    /// polynomial over the step (the base velocity follows the acceleration).
    pub v_base: f64,
    pub a_base: [f64; 3],
    pub time: f64,
    pub z: f64,
    pub v: f64,
    /// Coil current, A (a state with an inductance only).
    pub current: f64,
    pub regime: Regime,
    pub energies: Energies,
    /// Regime switches since the start.
    pub switches: u64,
    /// The excitation's phase at the time last stepped to, carried from
    /// step to step as the linear stepper carries its (an importer's time a
    /// few ulps off is turned to). State, not cache: a resumed FMU state
    /// continues on the same bits.
    pub phase: Option<Phase>,
    /// Derived data, rebuilt on demand: never serialized, and copied in
    /// place (no allocation) when an FMU state is taken or restored.
    #[serde(skip)]
    cache: PieceCache,
}

impl Clone for ExtendedHarvester {
    fn clone(&self) -> Self {
        let mut to = Self::new(self.params, self.ext, self.r_load, self.time);
        to.clone_from(self);
        to
    }

    /// In place, the cache's filled slots only: what an FMU state update
    /// does each time, with no allocation and no copy of empty storage.
    fn clone_from(&mut self, source: &Self) {
        let Self {
            params,
            ext,
            r_load,
            v_base,
            a_base,
            time,
            z,
            v,
            current,
            regime,
            energies,
            switches,
            phase,
            cache,
        } = source;
        (self.params, self.ext, self.r_load, self.v_base, self.a_base) = (*params, *ext, *r_load, *v_base, *a_base);
        (self.time, self.z, self.v, self.current) = (*time, *z, *v, *current);
        (self.regime, self.energies, self.switches, self.phase) = (*regime, *energies, *switches, *phase);
        self.cache.clone_from(cache);
    }
}

/// One piece of a regime: its exponential and its Gram matrices' forms.
#[derive(Clone, Copy, Debug)]
struct Piece {
    /// `exp(M tau)` by columns.
    phi: [[f64; N]; N],
    /// The Gram matrices as weights of the products `x_i x_j`, `i <= j`, in
    /// [`pair`] order (off the diagonal both triangles' entries), one lane
    /// per integral in [`LANES`] order: a form is then a sum over the pairs
    /// with every lane at once, which the compiler vectorizes.
    forms: [[f64; 4]; PAIRS],
    /// The current is a state that moves (a coil, the bridge conducting):
    /// else from 0 it stays 0.
    current_moves: bool,
    /// Its forms hold the leading entries' pairs only (from the regime's
    /// primitive, for a state without the external input), until a state
    /// with the external input completes them from Van Loan's.
    leading_only: bool,
}

/// The pairs `(i, j)`, `i <= j`, of the state's entries.
const PAIRS: usize = N * (N + 1) / 2;

/// A pair's place, column by column: the pairs of the first `k` entries
/// come first, `k (k + 1) / 2` of them.
const fn pair(i: usize, j: usize) -> usize {
    j * (j + 1) / 2 + i
}

/// Which integral of [`ExtendedHarvester::integrals`] each lane of
/// [`Piece::forms`] holds: the two every regime takes first (`v^2`, the
/// base's power), then the coil's (`I^2`, `z' I`).
const LANES: [usize; 4] = [0, 2, 1, 3];

/// A piece's key: its regime, its length and the load it was made for.
type Key = [u64; 3];

/// How many recurring pieces are kept: a piece length for each regime a run
/// visits (and a stiff regime's rungs), a few dozen with every extension on.
const CACHE_CAPACITY: usize = 64;
/// How many of the slots found last are tried first.
const RECENT: usize = 4;

/// The recurring pieces, replaced round-robin once full. Its storage is
/// taken once, at the first piece (or the first copy into it), for the full
/// capacity: a step, or an FMU state taken or restored in place, allocates
/// nothing after that. Everything in it is a function of its key (and of the
/// parameters, fixed over a run) alone, so that a fresh instance rebuilds
/// the very same bits.
#[derive(Debug, Default)]
struct PieceCache {
    /// The keys apart from the pieces, so that a search reads 64 keys and
    /// not 64 pieces of 4 kB.
    keys: Vec<Key>,
    pieces: Vec<Piece>,
    next: usize,
    /// The slots found last, the latest first: from step to step the same
    /// few pieces recur (one a regime, and the regimes a run goes through in turn).
    recent: [usize; RECENT],
    /// The regimes visited last with what depends on each alone (a run
    /// alternates between a few), replaced round-robin, and the one stepped
    /// last.
    regimes: Vec<RegimeData>,
    next_regime: usize,
    current: usize,
    /// The coefficients, for the load they were made for.
    coefficients: Option<(u64, Coefficients)>,
    /// A march's expansion, kept rather than zeroed for each (1.9 kB);
    /// written before it is read, so that what it holds between marches
    /// does not matter.
    expansion: Expansion,
}

/// How many regimes' data are kept: the regimes a run goes through in turn.
const REGIME_CAPACITY: usize = 32;

/// What a step needs of its regime, built once per visit of the regime
/// rather than once per piece.
#[derive(Clone, Copy, Debug)]
struct RegimeData {
    regime: Regime,
    r_load: u64,
    matrix: Mat,
    /// [`balanced_norm`] of the matrix.
    norm: f64,
    /// `1 / D`, `D` its [`balance`]: the weights of the state's entries in
    /// the balanced norm.
    weights: [f64; N],
    /// Where the matrix's nonzero entries may be, for the expansions.
    layout: Layout,
    /// How its energies grow piece by piece.
    accrual: Accrual,
    exits: Exits,
    /// Each exit's rate `g M`, whose sign shows where `g` turns back.
    rates: [Row; MAX_EXITS],
    scan: f64,
    /// The energies' integrals as differences of quadratic forms, where
    /// the regime has them.
    primitive: Option<Primitive>,
    /// The length (its bits) and the slot of the regime's piece found
    /// last: from step to step a regime takes the same piece, which is
    /// then found without a search. [`NO_PIECE`] when none is, or its slot
    /// was given to another piece.
    last_piece: (u64, usize),
}

/// [`RegimeData::last_piece`] of none: the bits of a NaN, never a length.
const NO_PIECE: (u64, usize) = (u64::MAX, 0);

/// The rod's forces as rows, but the transmission's ([`ExtendedHarvester::forces`]).
struct Forces {
    /// The base's inertia, the spring, viscous and Coulomb friction.
    before: Row,
    /// The current, which the transmission's force per current scales.
    current: Row,
    /// An unclipped stop's.
    stop: Option<Row>,
}

impl Forces {
    /// `z''` as a row for the transmission's mass `m_eq` and force per
    /// current: Eq. 6 with friction, stops and the bridge.
    fn acceleration(&self, m_eq: f64, force_per_current: f64) -> Row {
        let mut f = self.before - self.current * force_per_current;
        if let Some(stop) = &self.stop {
            f -= stop;
        }
        f / m_eq
    }
}

/// How a regime's energies grow with a piece's integrals (`v^2`, `I^2`,
/// the base's power, `v I`) and its increments (`dz`, `dz'^2 / 2`, `dI`,
/// `tau`): the factors of [`ExtendedHarvester::accumulate`], zero where a
/// term does not apply, once per regime rather than branches per piece.
#[derive(Clone, Copy, Debug, Default)]
struct Accrual {
    /// Sliding (friction), with efficiency model 1's transmission loss,
    /// conducting (the circuit's energies).
    sliding: bool,
    transmission: bool,
    conducting: bool,
    /// Some energy takes `integral v^2` (viscous friction, a stop's
    /// damping, the current through the bridge without a coil): else a
    /// series needs not integrate it.
    takes_v2: bool,
    /// Friction: `F_c |dz|`, `c_v v^2` while sliding; efficiency model 1's
    /// transmission loss, `(b_r - b) integral z' z''` and `(k_r - k) integral z' I`.
    friction: [f64; 4],
    /// `integral z' I` from the state's (a coil) or from `v^2` and `dz`
    /// (`I = (K v - D chi) / R`).
    vi: [f64; 3],
    /// The stop's damping, `c_stop v^2`, unclipped.
    stop_v2: f64,
    /// A clipped stop's edge `side s`, whose spring energy is lost.
    clipped_at: Option<f64>,
    /// `integral I^2`: the state's (a coil), else from `v^2`, `dz`, `tau`.
    i2: [f64; 4],
    /// `integral |I|` from `dz`, `tau`, `dI` (`L dI = K dz - D chi tau - R integral I`).
    i_abs: [f64; 3],
    /// `R_int I^2`, the load's `R_load I^2`, the diodes' `2 V_d |I|`, the
    /// battery's `V_bat |I| + R_bat I^2`.
    internal: f64,
    load: f64,
    diode: f64,
    bat: [f64; 2],
}

impl Clone for PieceCache {
    fn clone(&self) -> Self {
        let mut c = Self::default();
        c.clone_from(self);
        c
    }

    /// Copies the filled slots only, into storage of the full capacity.
    fn clone_from(&mut self, source: &Self) {
        if source.keys.is_empty() && source.regimes.is_empty() {
            self.keys.clear();
            self.pieces.clear();
            self.regimes.clear();
        } else {
            self.reserve();
            self.keys.clone_from(&source.keys);
            self.pieces.clone_from(&source.pieces);
            self.regimes.clone_from(&source.regimes);
        }
        (self.next, self.recent) = (source.next, source.recent);
        (self.next_regime, self.current) = (source.next_regime, source.current);
        self.coefficients = source.coefficients;
    }
}

impl PieceCache {
    fn reserve(&mut self) {
        self.keys.reserve_exact(CACHE_CAPACITY.saturating_sub(self.keys.len()));
        self.pieces
            .reserve_exact(CACHE_CAPACITY.saturating_sub(self.pieces.len()));
        self.regimes
            .reserve_exact(REGIME_CAPACITY.saturating_sub(self.regimes.len()));
    }

    fn find(&mut self, key: &Key) -> Option<usize> {
        if self.keys.get(self.recent[0]) == Some(key) {
            return Some(self.recent[0]);
        }
        if let Some(i) = self.recent.iter().position(|&slot| self.keys.get(slot) == Some(key)) {
            let slot = self.recent[i];
            self.recent.copy_within(..i, 1);
            self.recent[0] = slot;
            return Some(slot);
        }
        let slot = self.keys.iter().position(|k| k == key)?;
        self.remember(slot);
        Some(slot)
    }

    fn remember(&mut self, slot: usize) {
        self.recent.copy_within(..RECENT - 1, 1);
        self.recent[0] = slot;
    }

    /// The slot `piece` is stored in under `key`.
    fn insert(&mut self, key: Key, piece: Piece) -> usize {
        let slot = if self.keys.len() < CACHE_CAPACITY {
            self.reserve();
            self.keys.push(key);
            self.pieces.push(piece);
            self.keys.len() - 1
        } else {
            let slot = self.next;
            (self.keys[slot], self.pieces[slot]) = (key, piece);
            self.next = (slot + 1) % CACHE_CAPACITY;
            for d in &mut self.regimes {
                if d.last_piece.1 == slot {
                    d.last_piece = NO_PIECE;
                }
            }
            slot
        };
        self.remember(slot);
        slot
    }

    fn piece(&self, slot: usize) -> &Piece {
        &self.pieces[slot]
    }

    fn piece_mut(&mut self, slot: usize) -> &mut Piece {
        &mut self.pieces[slot]
    }

    /// The data of the regime last found ([`PieceCache::find_regime`]) or
    /// made ([`ExtendedHarvester::new_regime_data`]).
    fn regime(&self) -> &RegimeData {
        &self.regimes[self.current]
    }

    fn regime_mut(&mut self) -> &mut RegimeData {
        &mut self.regimes[self.current]
    }

    /// [`PieceCache::regime`] and the expansion, for [`march`].
    fn march_parts(&mut self) -> (&RegimeData, &mut Expansion) {
        (&self.regimes[self.current], &mut self.expansion)
    }

    /// Makes `regime`'s data (for `r_load`) the current, if kept.
    #[inline(always)]
    fn find_regime(&mut self, regime: Regime, r_load: u64) -> bool {
        let found = |d: &RegimeData| d.regime == regime && d.r_load == r_load;
        self.regimes.get(self.current).is_some_and(found) || self.search_regime(found)
    }

    /// [`Self::find_regime`] past the current (after a switch): makes the
    /// first regime's data that is `found` the current.
    #[inline(never)]
    fn search_regime(&mut self, found: impl Fn(&RegimeData) -> bool) -> bool {
        match self.regimes.iter().position(found) {
            Some(i) => {
                self.current = i;
                true
            }
            None => false,
        }
    }

    fn insert_regime(&mut self, data: RegimeData) {
        if self.regimes.len() < REGIME_CAPACITY {
            self.reserve();
            self.regimes.push(data);
            self.current = self.regimes.len() - 1;
        } else {
            self.current = self.next_regime;
            self.regimes[self.current] = data;
            self.next_regime = (self.current + 1) % REGIME_CAPACITY;
        }
    }
}

/// The most exits a regime has: two each for sticking (break away either
/// way), the stops (hit either side, or leave and clip) and the bridge, and
/// while sliding the halt and the two power directions.
const MAX_EXITS: usize = 8;

/// How far ahead a choice made at a switch is judged, s: at the switch the
/// deciding quantity is 0 to rounding (a torque, or a guard that an
/// importer's root finder left on either side of 0), so it is taken on its
/// rate this far ahead, where what holds just after the switch shows.
const AHEAD: f64 = 1e-9;

/// How many exit guards [`ExtendedHarvester::exit_guards`] reports.
pub const EXIT_SLOTS: usize = MAX_EXITS;

/// A regime's exits with their rows, in fixed storage.
#[derive(Clone, Copy, Debug)]
struct Exits {
    rows: [(Exit, Row); MAX_EXITS],
    len: usize,
}

impl Exits {
    fn new() -> Self {
        Self {
            rows: [(Exit::Halt, Row::zeros()); MAX_EXITS],
            len: 0,
        }
    }

    fn clear(&mut self) {
        self.len = 0;
    }

    fn push(&mut self, exit: (Exit, Row)) {
        self.rows[self.len] = exit;
        self.len += 1;
    }

    fn iter(&self) -> std::slice::Iter<'_, (Exit, Row)> {
        self.rows[..self.len].iter()
    }
}

/// A boundary of a regime: leave when `g . xi > 0`.
#[derive(Clone, Copy, Debug)]
enum Exit {
    /// Sliding velocity reaches 0.
    Halt,
    /// Stuck: the driving force exceeds static friction, upward (+1) or downward.
    BreakAway(i8),
    /// Free: reaching the stop on this side.
    Hit(i8),
    /// On a stop: leaving it.
    Leave,
    /// On a stop: its force would pull (to the clipped regime), or pushes again.
    Clip,
    Unclip,
    /// Blocking: the EMF exceeds the threshold on this side.
    Open(i8),
    /// Conducting: the current reaches 0.
    Close,
    /// Efficiency model 1: the power through the gearhead, or the screw,
    /// changes direction.
    Gear,
    Screw,
}

impl ExtendedHarvester {
    pub fn new(params: Params, ext: Extensions, r_load: f64, start_time: f64) -> Self {
        let mut h = Self {
            params,
            ext,
            r_load,
            v_base: 0.0,
            a_base: [0.0; 3],
            time: start_time,
            z: params.z0,
            v: params.v0,
            current: 0.0,
            regime: Regime {
                slide: 1,
                stop: 0,
                clipped: false,
                conduct: 1,
                gear: 0,
                screw: 0,
            },
            energies: Energies::default(),
            switches: 0,
            phase: None,
            cache: PieceCache::default(),
        };
        h.regime = h.classify(&h.xi());
        h
    }

    /// The coefficients the last step kept, if made for this load; for the
    /// stepper only, whose cache takes the parameters as fixed (a model's
    /// derivatives move them in place and ask [`Self::coefficients`]).
    fn kept_coefficients(&self) -> Option<&Coefficients> {
        match &self.cache.coefficients {
            Some((r_load, c)) if *r_load == self.r_load.to_bits() => Some(c),
            _ => None,
        }
    }

    /// `f` of the kept coefficients, or of ones made afresh if there are
    /// none, without copying the kept ones.
    #[inline(always)]
    fn with_kept<R>(&self, f: impl FnOnce(&Coefficients) -> R) -> R {
        match self.kept_coefficients() {
            Some(c) => f(c),
            None => f(&self.coefficients()),
        }
    }

    /// A copy of the kept coefficients (made afresh if there are none).
    fn kept(&self) -> Coefficients {
        self.with_kept(|c| *c)
    }

    fn coefficients(&self) -> Coefficients {
        let p = &self.params;
        let g = p.k_g * p.eta_g * p.shaft_speed_per_velocity();
        let (r_circuit, threshold) = match self.ext.load_type {
            0 => (p.r_int + self.r_load, 0.0),
            1 => (p.r_int + self.r_load, 2.0 * self.ext.v_d),
            _ => (p.r_int + self.ext.r_bat, 2.0 * self.ext.v_d + self.ext.v_bat),
        };
        let d = p.screw_coefficient();
        let power_flow = self.ext.efficiency_model == 1;
        let (motor_inertance, screw_inertance) = (p.j_m * p.k_g * p.k_g / (d * d), (p.j_g + p.j_b) / (d * d));
        let gear_factors = [1.0 / p.eta_g, self.ext.eta_g_back];
        let screw_factors = [1.0 / p.eta_b, self.ext.eta_b_back];
        // The back factors are the smallest (eta <= 1): the lightest regime.
        let lightest = p.m + screw_factors[1] * (gear_factors[1] * motor_inertance + screw_inertance);
        let (m_eq, g) = if power_flow {
            (lightest, p.k_g / d)
        } else {
            (p.equivalent_mass(), g)
        };
        let w = p.excitation_pulsation();
        let rate = ((p.k + self.ext.k_stop) / m_eq).sqrt().max(w).max(1e-3);
        Coefficients {
            m: p.m,
            m_eq,
            k: p.k,
            emf: p.k_e * g,
            force_per_current: p.k_t * g,
            power_flow,
            motor_inertance,
            screw_inertance,
            gear_factors,
            screw_factors,
            r_circuit,
            conductance: 1.0 / r_circuit,
            threshold,
            l_coil: self.ext.l_coil,
            w,
            amplitude: p.amplitude,
            // A tenth of the stepper's piece budget, for the switches.
            longest_step: 1e5 * 0.05 / rate,
        }
    }

    fn xi(&self) -> Vec10 {
        self.xi_with(&self.coefficients())
    }

    fn xi_with(&self, c: &Coefficients) -> Vec10 {
        let Phase { sin: s, cos: c, .. } = Phase::at(self.phase, c.w, self.time);
        let [a, a1, a2] = self.a_base;
        vector([self.z, self.v, s, c, 1.0, self.current, self.v_base, a, a1, a2])
    }

    /// The base acceleration `y''` as a row.
    fn base_acceleration(c: &Coefficients) -> Row {
        let mut r = Row::zeros();
        r[S] = -c.amplitude * c.w * c.w;
        r[A] = 1.0;
        r
    }

    /// The base velocity `y'` as a row.
    fn base_velocity(c: &Coefficients) -> Row {
        let mut r = Row::zeros();
        r[C] = c.amplitude * c.w;
        r[YV] = 1.0;
        r
    }

    /// Stop force row (regardless of clipping) on side `side`.
    fn stop_force(&self, side: i8) -> Row {
        let mut r = Row::zeros();
        r[Z] = self.ext.k_stop;
        r[V] = self.ext.c_stop;
        r[ONE] = -f64::from(side) * self.ext.k_stop * self.ext.stroke_max;
        r
    }

    /// Current row in a conducting regime (the plain resistor included).
    fn current(c: &Coefficients, conduct: i8) -> Row {
        let mut r = Row::zeros();
        if c.l_coil > 0.0 {
            r[I] = 1.0;
        } else if conduct != 0 {
            r[V] = c.emf / c.r_circuit;
            r[ONE] = -f64::from(conduct) * c.threshold / c.r_circuit;
        }
        r
    }

    /// The mass `m + b` the rod's acceleration moves and the transmission's
    /// force per current in `regime`: efficiency model 0's `m_eq` and `k_t G`;
    /// in model 1 `F_t = e_b (e_g (k_t I + J_m w_m') k_g + (J_g + J_b) w_s') / d`
    /// with the gearhead's and the screw's factors `e` of the directions the
    /// power flows in (lossless, 1, where none flows).
    fn transmission(c: &Coefficients, regime: Regime) -> (f64, f64) {
        if !c.power_flow {
            return (c.m_eq, c.force_per_current);
        }
        let factor = |direction: i8, factors: [f64; 2]| match direction {
            1 => factors[0],
            -1 => factors[1],
            _ => 1.0,
        };
        let (e_g, e_b) = (
            factor(regime.gear, c.gear_factors),
            factor(regime.screw, c.screw_factors),
        );
        let inertance = e_b * (e_g * c.motor_inertance + c.screw_inertance);
        (c.m + inertance, e_b * e_g * c.force_per_current)
    }

    /// Efficiency model 1: the motor's torque `k_t I + J_m w_m'` and the
    /// screw's `T_g + (J_g + J_b) w_s'` in `regime`, as rows, each scaled to a
    /// force at the rod (times `k_g / d` and `1 / d`, positive factors).
    fn torques(&self, c: &Coefficients, regime: Regime) -> (Row, Row) {
        let a = self.acceleration(c, regime);
        let motor = Self::current(c, regime.conduct) * c.force_per_current + a * c.motor_inertance;
        (motor, motor * Self::gear_factor(c, regime.gear) + a * c.screw_inertance)
    }

    /// The gearhead's factor `e_g` in the power direction `gear` (1 where
    /// none flows).
    fn gear_factor(c: &Coefficients, gear: i8) -> f64 {
        match gear {
            1 => c.gear_factors[0],
            -1 => c.gear_factors[1],
            _ => 1.0,
        }
    }

    /// Efficiency model 1, sliding in `regime.slide`'s direction: the power
    /// directions that hold at `xi`. The rod's equation with the transmission
    /// force continuous and increasing in `z''` has one solution, so one
    /// combination is consistent; at a switch the torque that changed sign is
    /// 0 to rounding, so each combination is judged 1e-9 s ahead on its own
    /// exact solution (its margins and their rates), which makes the choice
    /// the one that holds just after the switch.
    fn resolve_power(&self, c: &Coefficients, mut regime: Regime, xi: &Vec10) -> Regime {
        if !c.power_flow {
            return regime;
        }
        if regime.slide == 0 {
            (regime.gear, regime.screw) = (0, 0);
            return regime;
        }
        let slide = f64::from(regime.slide);
        let mut best = (f64::NEG_INFINITY, regime);
        // The candidates differ in the transmission's mass and force per
        // current only: the torques' values and rates from a few dot
        // products of the forces, shared. The rate `M xi` is the same but
        // for its acceleration's entry, `z'' = a . xi`.
        let f = self.forces(c, regime);
        let common = Self::rate_but_the_acceleration(c, regime, xi);
        let stop = f.stop.unwrap_or_else(Row::zeros);
        let at = |x: &Vec10| [row_dot(&f.before, x), row_dot(&f.current, x), row_dot(&stop, x)];
        let ([bx, cx, sx], [br, cr, sr]) = (at(xi), at(&common));
        let [bv, cv, sv] = [f.before[V], f.current[V], stop[V]];
        for (gear, screw) in [(1, 1), (-1, -1), (-1, 1), (1, -1)] {
            let r = Regime { gear, screw, ..regime };
            let (m_r, k_r) = Self::transmission(c, r);
            let e_g = Self::gear_factor(c, gear);
            // The acceleration row `a`: along the state, along the common
            // rate, and its own entry of `z'`; then along the whole rate.
            let a_x = (bx - k_r * cx - sx) / m_r;
            let a_rate = (br - k_r * cr - sr) / m_r + (bv - k_r * cv - sv) / m_r * a_x;
            let current_rate = cr + cv * a_x;
            // Self::torques' rows, along the state and the rate.
            let motor = [
                cx * c.force_per_current + a_x * c.motor_inertance,
                current_rate * c.force_per_current + a_rate * c.motor_inertance,
            ];
            let screw_torque = [
                motor[0] * e_g + a_x * c.screw_inertance,
                motor[1] * e_g + a_rate * c.screw_inertance,
            ];
            let ahead = |[value, rate]: [f64; 2], direction: i8| slide * f64::from(direction) * (value + AHEAD * rate);
            let margin = ahead(motor, gear).min(ahead(screw_torque, screw));
            if margin > best.0 {
                best = (margin, r);
            }
        }
        best.1
    }

    /// The force at rest that would move the rod: `-k z - F_stop - m y''`.
    fn driving_force(&self, c: &Coefficients, regime: Regime) -> Row {
        let mut r = -Self::base_acceleration(c) * c.m;
        r[Z] -= c.k;
        if c.l_coil > 0.0 {
            // A current through the coil keeps its torque at rest (with no
            // power flowing: the lossless force in efficiency model 1).
            r[I] -= Self::transmission(c, regime).1;
        }
        if regime.stop != 0 && !regime.clipped {
            let mut stop = self.stop_force(regime.stop);
            stop[V] = 0.0;
            r -= stop;
        }
        r
    }

    /// `z''` as a row: Eq. 6 with friction, stops and the bridge.
    fn acceleration(&self, c: &Coefficients, regime: Regime) -> Row {
        if regime.slide == 0 {
            return Row::zeros();
        }
        let (m_eq, force_per_current) = Self::transmission(c, regime);
        self.forces(c, regime).acceleration(m_eq, force_per_current)
    }

    /// The forces on the sliding rod in `regime` apart from the
    /// transmission's mass and force per current, which efficiency model 1's
    /// power directions change.
    fn forces(&self, c: &Coefficients, regime: Regime) -> Forces {
        let mut before = -Self::base_acceleration(c) * c.m;
        before[Z] -= c.k;
        before[V] -= self.ext.c_v;
        before[ONE] -= f64::from(regime.slide) * self.ext.f_c;
        Forces {
            before,
            current: Self::current(c, regime.conduct),
            stop: (regime.stop != 0 && !regime.clipped).then(|| self.stop_force(regime.stop)),
        }
    }

    fn matrix(&self, c: &Coefficients, regime: Regime) -> Mat {
        let mut m = Mat::zeros();
        if regime.slide != 0 {
            m[(Z, V)] = 1.0;
            m.set_row(V, &self.acceleration(c, regime));
        }
        if c.l_coil > 0.0 && regime.conduct != 0 {
            // L I' = V - D chi - R I.
            m[(I, V)] = c.emf / c.l_coil;
            m[(I, ONE)] = -f64::from(regime.conduct) * c.threshold / c.l_coil;
            m[(I, I)] = -c.r_circuit / c.l_coil;
        }
        m[(YV, A)] = 1.0;
        m[(S, C)] = c.w;
        m[(C, S)] = -c.w;
        m[(A, A1)] = 1.0;
        m[(A1, A2)] = 1.0;
        m
    }

    /// `M xi` for [`Self::matrix`]'s `M` but its acceleration's entry
    /// (`z'' = a . xi`, left 0), without the matrix: row by row, the same sums.
    fn rate_but_the_acceleration(c: &Coefficients, regime: Regime, xi: &Vec10) -> Vec10 {
        let x = &xi.data.0[0];
        let mut rate = [0.0; N];
        if regime.slide != 0 {
            rate[Z] = x[V];
        }
        if c.l_coil > 0.0 && regime.conduct != 0 {
            rate[I] = c.emf / c.l_coil * x[V]
                + -f64::from(regime.conduct) * c.threshold / c.l_coil * x[ONE]
                + -c.r_circuit / c.l_coil * x[I];
        }
        rate[YV] = x[A];
        rate[S] = c.w * x[C];
        rate[C] = -c.w * x[S];
        rate[A] = x[A1];
        rate[A1] = x[A2];
        vector(rate)
    }

    /// Every exit of `regime` with its row `g` (leave when `g . xi > 0`).
    fn exit_rows(&self, c: &Coefficients, regime: Regime, out: &mut Exits) {
        out.clear();
        if self.ext.f_s > 0.0 {
            if regime.slide == 0 {
                let drive = self.driving_force(c, regime);
                let mut up = drive;
                up[ONE] -= self.ext.f_s;
                let mut down = -drive;
                down[ONE] -= self.ext.f_s;
                out.push((Exit::BreakAway(1), up));
                out.push((Exit::BreakAway(-1), down));
            } else {
                let mut g = Row::zeros();
                g[V] = -f64::from(regime.slide);
                out.push((Exit::Halt, g));
            }
        } else if c.power_flow && regime.slide != 0 {
            // The velocity's sign sets the power directions: its reversal
            // is a switch without friction too.
            let mut g = Row::zeros();
            g[V] = -f64::from(regime.slide);
            out.push((Exit::Halt, g));
        }
        if c.power_flow && regime.slide != 0 {
            // Leave when a torque turns against its power direction.
            let (motor, screw) = self.torques(c, regime);
            let slide = f64::from(regime.slide);
            out.push((Exit::Gear, -motor * (slide * f64::from(regime.gear))));
            out.push((Exit::Screw, -screw * (slide * f64::from(regime.screw))));
        }
        if self.ext.stroke_max > 0.0 {
            let s = self.ext.stroke_max;
            if regime.stop == 0 {
                for side in [1i8, -1] {
                    let mut g = Row::zeros();
                    g[Z] = f64::from(side);
                    g[ONE] = -s;
                    out.push((Exit::Hit(side), g));
                }
            } else {
                let side = f64::from(regime.stop);
                let mut g = Row::zeros();
                g[Z] = -side;
                g[ONE] = s;
                out.push((Exit::Leave, g));
                if self.ext.c_stop > 0.0 {
                    // The stop's force along the side it pushes towards.
                    let push = self.stop_force(regime.stop) * side;
                    if regime.clipped {
                        out.push((Exit::Unclip, push));
                    } else {
                        out.push((Exit::Clip, -push));
                    }
                }
            }
        }
        if self.ext.load_type != 0 {
            if regime.conduct == 0 {
                for side in [1i8, -1] {
                    let mut g = Row::zeros();
                    g[V] = f64::from(side) * c.emf;
                    g[ONE] = -c.threshold;
                    out.push((Exit::Open(side), g));
                }
            } else {
                out.push((
                    Exit::Close,
                    -Self::current(c, regime.conduct) * f64::from(regime.conduct),
                ));
            }
        }
    }

    /// The regime that holds at `xi` from scratch (at the start of a run).
    fn classify(&self, xi: &Vec10) -> Regime {
        let c = self.coefficients();
        let (z, v) = (xi[Z], xi[V]);
        let s = self.ext.stroke_max;
        let mut r = Regime {
            slide: 1,
            stop: 0,
            clipped: false,
            conduct: 1,
            gear: 0,
            screw: 0,
        };
        if s > 0.0 && z.abs() > s {
            r.stop = z.signum() as i8;
            let push = (self.stop_force(r.stop) * xi)[0] * z.signum();
            r.clipped = push < 0.0;
        }
        if self.ext.load_type != 0 {
            let emf = c.emf * v;
            r.conduct = if emf > c.threshold {
                1
            } else if emf < -c.threshold {
                -1
            } else {
                0
            };
        }
        if v != 0.0 {
            r.slide = v.signum() as i8;
        } else if self.ext.f_s > 0.0 {
            let drive = (self.driving_force(&c, r) * xi)[0];
            r.slide = if drive.abs() <= self.ext.f_s {
                0
            } else {
                drive.signum() as i8
            };
        } else if c.power_flow {
            // No friction, at rest: the rod sets off the way it is driven.
            let drive = (self.driving_force(&c, Regime { slide: 0, ..r }) * xi)[0];
            r.slide = if drive < 0.0 { -1 } else { 1 };
        } else {
            // No friction: the direction is immaterial.
            r.slide = 1;
        }
        self.resolve_power(&c, r, xi)
    }

    /// The regime after `exit` at `xi`.
    fn switch(&self, c: &Coefficients, exit: Exit, xi: &Vec10) -> Regime {
        let mut r = self.regime;
        match exit {
            // Without friction (efficiency model 1 only): the rod reverses.
            Exit::Halt if self.ext.f_s == 0.0 => r.slide = -r.slide,
            Exit::Halt => {
                let stuck = Regime {
                    slide: 0,
                    gear: 0,
                    screw: 0,
                    ..r
                };
                let drive = (self.driving_force(c, stuck) * xi)[0];
                r.slide = if drive.abs() <= self.ext.f_s {
                    0
                } else {
                    drive.signum() as i8
                };
            }
            Exit::BreakAway(side) => r.slide = side,
            Exit::Hit(side) => {
                r.stop = side;
                r.clipped = false;
            }
            Exit::Leave => {
                r.stop = 0;
                r.clipped = false;
            }
            Exit::Clip => r.clipped = true,
            Exit::Unclip => r.clipped = false,
            Exit::Open(side) => r.conduct = side,
            Exit::Close => r.conduct = 0,
            Exit::Gear | Exit::Screw => {}
        }
        // Any switch may move the acceleration (a stop's damping, sticking)
        // and with it the torques: the power directions afresh.
        self.resolve_power(c, r, xi)
    }

    /// Every instantaneous quantity the FMU reports, in the current regime.
    pub fn snapshot(&self) -> Snapshot {
        let c = self.coefficients();
        let xi = self.xi();
        let r = self.regime;
        let dot = |row: Row| (row * xi)[0];
        let acceleration = dot(self.acceleration(&c, r));
        let current = if r.conduct != 0 || c.l_coil > 0.0 {
            dot(Self::current(&c, r.conduct))
        } else {
            0.0
        };
        let base_acceleration = dot(Self::base_acceleration(&c));
        let f_stop = if r.stop != 0 && !r.clipped {
            dot(self.stop_force(r.stop))
        } else {
            0.0
        };
        Snapshot {
            acceleration,
            current,
            emf: c.emf * self.v,
            base_velocity: dot(Self::base_velocity(&c)),
            base_acceleration,
            f_stop,
            mode: r.code(),
        }
    }

    /// The longest step [`ExtendedHarvester::step`] completes: its pieces are
    /// bounded, and it takes at most a piece for each twentieth of a radian
    /// of the fastest oscillation (the stroke on its stiffest stop, or the
    /// excitation), and one for each switch (a guarded piece spans three,
    /// and is taken again in twentieths where an exit turns back).
    pub fn max_step(&self) -> f64 {
        self.with_kept(|c| c.longest_step)
    }

    /// Classifies the regime afresh from the state and inputs (before the
    /// first step, once the inputs are known).
    pub fn reclassify(&mut self) {
        self.regime = self.classify(&self.xi());
    }

    /// The value of each exit's guard in the current regime, in the order of
    /// its exits (the regime is left where one turns positive), and -1 in
    /// the slots beyond its exits: Model Exchange's event indicators.
    pub fn exit_guards(&self) -> [f64; EXIT_SLOTS] {
        let c = self.coefficients();
        let xi = self.xi();
        let mut rows = Exits::new();
        self.exit_rows(&c, self.regime, &mut rows);
        let mut out = [-1.0; EXIT_SLOTS];
        for (slot, (_, g)) in out.iter_mut().zip(rows.iter()) {
            *slot = (g * xi)[0];
        }
        out
    }

    /// The state's rates in the current regime at the current state, time
    /// and inputs: what Model Exchange integrates (the same terms the
    /// stepper's pieces integrate exactly).
    pub fn rates(&self) -> Rates {
        let c = self.coefficients();
        let xi = self.xi();
        let r = self.regime;
        let rate = self.matrix(&c, r) * xi;
        let dot = |row: Row| (row * xi)[0];
        let (z, v) = (xi[Z], xi[V]);
        // The powers of the energies that accumulate integrates: the same
        // factors, on `v` for `dz`, `v^2`, `v z''`, `v I`, `I^2` and `|I|`.
        let a = self.accrual(&c, r);
        let current = if a.conducting {
            dot(Self::current(&c, r.conduct))
        } else {
            0.0
        };
        let mut friction = 0.0;
        if a.sliding {
            friction = a.friction[0] * f64::from(r.slide) * v + a.friction[1] * v * v;
            if a.transmission {
                friction += a.friction[2] * v * rate[V] + a.friction[3] * v * current;
            }
        }
        let stop = match a.clipped_at {
            Some(edge) => -self.ext.k_stop * (z - edge) * v,
            None => a.stop_v2 * v * v,
        };
        let (i2, i_abs) = (current * current, f64::from(r.conduct) * current);
        let body_acceleration = dot(self.acceleration(&c, r) + Self::base_acceleration(&c));
        Rates {
            velocity: rate[Z],
            acceleration: rate[V],
            current: rate[I],
            base_velocity: rate[YV],
            base_acceleration: rate[A],
            input: c.m * body_acceleration * dot(Self::base_velocity(&c)),
            load: a.load * i2,
            internal: a.internal * i2,
            friction,
            stop,
            diode: a.diode * i_abs,
            bat: a.bat[0] * i_abs + a.bat[1] * i2,
        }
    }

    /// A Model Exchange event: leaves, one after the other, every exit that
    /// holds now or 1e-9 s ahead on the current regime's rates (the
    /// importer's solver locates a crossing to its own tolerance, on either
    /// side of it; the power directions are judged as far
    /// ahead). A velocity or a current that reached 0 is set to 0, the
    /// importer having overshot it by its tolerance. Returns whether `z`,
    /// `v` or the current jumped.
    pub fn event(&mut self) -> bool {
        let c = self.coefficients();
        let mut xi = self.xi();
        let before = (xi[Z], xi[V], xi[I]);
        let mut rows = Exits::new();
        // A cascade (a stop reached and its force clipped) is short; the
        // bound only keeps a pair of exits that undo each other finite.
        for _ in 0..2 * EXIT_SLOTS {
            let r = self.regime;
            let rate = self.matrix(&c, r) * xi;
            self.exit_rows(&c, r, &mut rows);
            let held = rows
                .iter()
                .map(|&(exit, g)| (exit, (g * xi)[0] + AHEAD * (g * rate)[0]))
                .filter(|(_, ahead)| *ahead > 0.0)
                .max_by(|a, b| a.1.total_cmp(&b.1));
            let Some((exit, _)) = held else { break };
            self.regime = self.switch(&c, exit, &xi);
            if matches!(exit, Exit::Halt) || self.regime.slide == 0 {
                xi[V] = 0.0;
            }
            if self.regime.conduct == 0 {
                xi[I] = 0.0;
            }
            self.switches += 1;
        }
        (self.z, self.v, self.current) = (xi[Z], xi[V], xi[I]);
        before != (xi[Z], xi[V], xi[I])
    }

    /// `E_stored`: kinetic energy of the sprung mass and of the rotating
    /// parts, spring and end-stop energy.
    pub fn stored_energy(&self) -> f64 {
        let c = self.coefficients();
        let xi = self.xi();
        let y_v = (Self::base_velocity(&c) * xi)[0];
        let body = y_v + self.v;
        let over = (self.z.abs() - self.ext.stroke_max).max(0.0);
        let stop = if self.ext.stroke_max > 0.0 {
            0.5 * self.ext.k_stop * over * over
        } else {
            0.0
        };
        let magnetic = 0.5 * c.l_coil * self.current * self.current;
        // The rotating parts' J_m w_m^2 / 2 + (J_g + J_b) w_s^2 / 2: with
        // lossless kinematics in efficiency model 1, else the paper's b.
        let rotating = if c.power_flow {
            c.motor_inertance + c.screw_inertance
        } else {
            c.m_eq - c.m
        };
        0.5 * c.m * body * body + 0.5 * c.k * self.z * self.z + 0.5 * rotating * self.v * self.v + stop + magnetic
    }

    /// The quadratic forms of the energies in `regime`: `v^2`, `I^2` (the
    /// state's), the base's power and `v I` (the state's), each as the rows
    /// it pairs.
    fn forms(&self, c: &Coefficients, regime: Regime) -> [Pairing; 4] {
        let (mut e_v, mut e_i) = (Row::zeros(), Row::zeros());
        e_v[V] = 1.0;
        e_i[I] = 1.0;
        let body_acc = self.acceleration(c, regime) + Self::base_acceleration(c);
        [
            (e_v, e_v, 1.0),
            (e_i, e_i, 1.0),
            (body_acc, Self::base_velocity(c), c.m),
            (e_v, e_i, 1.0),
        ]
    }

    /// [`Self::forms`] that the energies take: `v^2` where an energy takes it
    /// ([`Accrual::takes_v2`]; not the rod's behind a blocking bridge without
    /// viscous friction, which is undamped and whose `integral v^2` has no
    /// primitive), the coil's with a coil only, `z' I` for the power flow's
    /// loss.
    fn wanted_forms(&self, c: &Coefficients, regime: Regime) -> [Option<Pairing>; 4] {
        let takes_v2 = self.accrual(c, regime).takes_v2;
        let wanted = [takes_v2, c.l_coil > 0.0, true, c.l_coil > 0.0 && c.power_flow];
        let mut pairings = [None; 4];
        for ((pairing, form), wanted) in pairings.iter_mut().zip(self.forms(c, regime)).zip(wanted) {
            *pairing = wanted.then_some(form);
        }
        pairings
    }

    /// `exp(M tau)` and `integral v^2`, `integral I^2` (the state's; with an
    /// inductance), the base's work and `integral v I` (the state's) over
    /// `tau` from `xi`, with one Van Loan exponential: the moments
    /// `W = integral xi xi^T` of the trajectory, whose trace against each
    /// form is its integral.
    fn integrals(&self, c: &Coefficients, m: &Mat, regime: Regime, xi: &Vec10, tau: f64) -> (Mat, [f64; 4]) {
        let moments = Some((xi.transpose(), xi.transpose(), 1.0));
        let (phi_t, [w, ..], _) = van_loan(&m.transpose(), &[moments, None, None, None], tau);
        let integrals = self
            .forms(c, regime)
            .map(|(a, b, scale)| symmetric(&a, &b).component_mul(&w).sum() * scale);
        (phi_t.transpose(), integrals)
    }

    /// The cache slot of the piece of the cached regime's data (`regime`) of
    /// length `tau`, made if new.
    /// `external`: for a state with the external input, whose forms need
    /// every pair.
    fn piece(&mut self, c: &Coefficients, regime: Regime, tau: f64, external: bool) -> usize {
        match self.hinted_piece(tau, external) {
            Some(slot) => slot,
            None => self.looked_up_piece(c, regime, tau, external),
        }
    }

    /// [`Self::piece`] where the regime's hint is another piece: looked up
    /// by its key, made if new, and made the hint.
    fn looked_up_piece(&mut self, c: &Coefficients, regime: Regime, tau: f64, external: bool) -> usize {
        let key = [regime.packed(), tau.to_bits(), self.r_load.to_bits()];
        let slot = match self.cache.find(&key) {
            Some(slot) if !(external && self.cache.piece(slot).leading_only) => slot,
            found => self.new_or_completed_piece(c, regime, tau, key, external, found),
        };
        self.cache.regime_mut().last_piece = (tau.to_bits(), slot);
        slot
    }

    /// The cached regime's piece of length `tau` from its hint, if it is the
    /// one it took last: [`Self::piece`] without the coefficients.
    #[inline(always)]
    fn hinted_piece(&self, tau: f64, external: bool) -> Option<usize> {
        let (length, slot) = self.cache.regime().last_piece;
        (length == tau.to_bits() && !(external && self.cache.piece(slot).leading_only)).then_some(slot)
    }

    /// [`Self::piece`] where it is new or lacks the external input's pairs.
    #[cold]
    #[inline(never)]
    fn new_or_completed_piece(
        &mut self,
        c: &Coefficients,
        regime: Regime,
        tau: f64,
        key: Key,
        external: bool,
        found: Option<usize>,
    ) -> usize {
        match found {
            Some(slot) => {
                self.complete_piece(c, regime, tau, slot);
                slot
            }
            None => self.new_piece(c, regime, tau, key, external),
        }
    }

    // Out of line: a step that finds its piece keeps a small frame.
    #[cold]
    #[inline(never)]
    fn new_piece(&mut self, c: &Coefficients, regime: Regime, tau: f64, key: Key, external: bool) -> usize {
        let d = self.cache.regime();
        let (m, primitive) = (d.matrix, d.primitive);
        // A regime with a primitive takes its leading pairs' forms from it
        // and its leading block's exponential from one of that block alone
        // (6 x 6: a fifth of the work; the external input's block does not
        // depend on the rest, so it is the whole exponential's), and the
        // rest, where needed, from Van Loan's of the whole.
        let leading_only = primitive.is_some() && !external;
        let (mut phi, mut increment) = (Mat::zeros(), Mat::zeros());
        let mut forms = [[0.0; 4]; PAIRS];
        if !leading_only {
            let grams;
            (phi, grams, increment) = van_loan(&m, &self.wanted_forms(c, regime), tau);
            gram_forms(&grams, &mut forms);
        }
        if let Some(primitive) = primitive {
            let block = m.fixed_view::<LEAD, LEAD>(0, 0).into_owned();
            let (phi_lead, _, increment_lead) = van_loan(&block, &[None; 4], tau);
            phi.fixed_view_mut::<LEAD, LEAD>(0, 0).copy_from(&phi_lead);
            increment.fixed_view_mut::<LEAD, LEAD>(0, 0).copy_from(&increment_lead);
            primitive.leading_forms(&increment, tau, &mut forms);
        }
        let current_moves = c.l_coil > 0.0 && regime.conduct != 0;
        self.cache.insert(
            key,
            Piece {
                phi: phi.data.0,
                forms,
                current_moves,
                leading_only,
            },
        )
    }

    /// The pairs and the exponential's columns with the external input of
    /// the piece in `slot`, which had the leading ones only: the same bits
    /// as if made with every pair at once.
    #[cold]
    #[inline(never)]
    fn complete_piece(&mut self, c: &Coefficients, regime: Regime, tau: f64, slot: usize) {
        let m = self.cache.regime().matrix;
        let (phi, grams, _) = van_loan(&m, &self.wanted_forms(c, regime), tau);
        let mut forms = [[0.0; 4]; PAIRS];
        gram_forms(&grams, &mut forms);
        let piece = self.cache.piece_mut(slot);
        piece.forms[LEAD_PAIRS..].copy_from_slice(&forms[LEAD_PAIRS..]);
        // The external input's columns (its rows below the leading block
        // are zero in the leading columns, and stay so).
        piece.phi[LEAD..].copy_from_slice(&phi.data.0[LEAD..]);
        piece.leading_only = false;
    }

    /// Makes the cache's regime data `regime`'s, unless it is already (the
    /// step looks up first itself, so that it copies the coefficients only
    /// for a new regime).
    #[cfg(test)]
    fn regime_data(&mut self, c: &Coefficients, regime: Regime) {
        if !self.cache.find_regime(regime, self.r_load.to_bits()) {
            self.new_regime_data(c, regime);
        }
    }

    /// `regime`'s data where the cache has none (the step and
    /// `regime_data` look it up first): made, and made the current.
    #[cold]
    #[inline(never)]
    fn new_regime_data(&mut self, c: &Coefficients, regime: Regime) {
        let r_load = self.r_load.to_bits();
        let matrix = self.matrix(c, regime);
        let mut exits = Exits::new();
        self.exit_rows(c, regime, &mut exits);
        let scales = balance(&matrix);
        let mut rates = [Row::zeros(); MAX_EXITS];
        for (rate, (_, g)) in rates.iter_mut().zip(exits.iter()) {
            *rate = g * matrix;
        }
        self.cache.insert_regime(RegimeData {
            regime,
            r_load,
            matrix,
            norm: balanced_norm(&matrix, &scales),
            weights: scales.map(|d| 1.0 / d),
            layout: Layout::of(&matrix),
            accrual: self.accrual(c, regime),
            exits,
            rates,
            scan: scan_length(&matrix),
            primitive: Primitive::new(&matrix, &self.wanted_forms(c, regime), &scales),
            last_piece: NO_PIECE,
        });
    }

    /// The piece of the cached regime for regimes too stiff for [`march`]
    /// (the coil's `R / L` into the resistor): cached exponentials of the
    /// lengths `scan / 2^k` (the rungs, which recur from piece to piece),
    /// the largest first, down to a rest that [`march`] takes in at most
    /// [`MAX_SUBINTERVALS`] sub-intervals. An exit that holds at a rung's end
    /// crossed within it (the scan's premise): the rung is then halved, its
    /// halves' rungs applied in turn, down to that length, and [`march`]
    /// locates the crossing there. `None` for a matrix that is not finite.
    fn ladder(&mut self, c: &Coefficients, xi: &Vec10, length: f64) -> Option<Outcome> {
        let (regime, unit, norm) = {
            let d = self.cache.regime();
            (d.regime, d.scan, d.norm)
        };
        // A rest of `|B| h` up to 4 (in sub-intervals of at most 1.5): a
        // longer one costs more in expansions than the rungs it saves.
        let reach = 4.0 / norm;
        if !reach.is_finite() {
            return None;
        }
        let (mut x, mut done, mut total) = (*xi, 0.0, [0.0; 4]);
        let external = !without_external(&xi.data.0[0]);
        let mut rung = unit;
        while length - done > reach {
            if length - done >= rung {
                let slot = self.piece(c, regime, rung, external);
                let (mut end, integrals) = apply(self.cache.piece(slot), c, &x);
                if !any_exit(self.cache.regime(), &end) {
                    add(&mut total, integrals);
                    (x, done) = (end, done + rung);
                    // A guarded piece spans more than one scan: the largest
                    // rung again while it fits.
                    continue;
                } else {
                    // Halved down to march's reach: the crossing is in the
                    // first half whose end an exit holds at.
                    while rung > reach {
                        rung *= 0.5;
                        let slot = self.piece(c, regime, rung, external);
                        let (mid, integrals) = apply(self.cache.piece(slot), c, &x);
                        if any_exit(self.cache.regime(), &mid) {
                            end = mid;
                        } else {
                            add(&mut total, integrals);
                            (x, done) = (mid, done + rung);
                        }
                    }
                    let (d, e) = self.cache.march_parts();
                    let outcome = march(d, c, &x, rung, Some(&end), e)?;
                    return Some(outcome.after(done, total));
                }
            }
            rung *= 0.5;
        }
        let rest = length - done;
        if rest <= 0.0 {
            return Some(Outcome::Through {
                end: x,
                integrals: total,
            });
        }
        let (d, e) = self.cache.march_parts();
        Some(march(d, c, &x, rest, None, e)?.after(done, total))
    }

    /// The piece of the cached regime by exponentials (Van Loan's moments,
    /// and Newton's method on `exp(M t)` for a switch): where [`Self::ladder`]
    /// cannot go (a matrix that is not finite), and the tests' reference;
    /// `known`, a cached piece's end state and integrals.
    fn exponential_piece(
        &self,
        c: &Coefficients,
        xi: &Vec10,
        length: f64,
        known: Option<(Vec10, [f64; 4])>,
    ) -> Outcome {
        let d = self.cache.regime();
        let (regime, m) = (d.regime, d.matrix);
        let (end, integrals) = known.unwrap_or_else(|| {
            let (phi, integrals) = self.integrals(c, &m, regime, xi, length);
            (phi * xi, integrals)
        });
        // Each exit that holds at the end crossed once in the piece
        // (the scan's premise): the earliest crossing is the switch.
        let Some((exit, tau, at)) = d
            .exits
            .iter()
            .filter(|(_, g)| row_dot(g, &end) > 0.0)
            .map(|&(exit, g)| {
                let (tau, x) = locate(&m, xi, &g, length, &end);
                (exit, tau, x)
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
        else {
            return Outcome::Through { end, integrals };
        };
        let (_, integrals) = self.integrals(c, &m, regime, xi, tau);
        Outcome::Exit {
            exit,
            tau,
            at,
            integrals,
        }
    }

    /// Advances by `h > 0` seconds, exactly; the external acceleration moves
    /// along its polynomial, the base velocity with it.
    pub fn step(&mut self, h: f64) {
        if self.kept_coefficients().is_none() {
            self.cache.coefficients = Some((self.r_load.to_bits(), self.coefficients()));
        }
        // A piece found and applied takes only these of the coefficients
        // (152 bytes, a call to copy): a switch, a new regime or a new piece
        // take a copy of them all (`Self::kept`).
        let (mut xi, coil, power_flow) = self.with_kept(|c| (self.xi_with(c), c.l_coil > 0.0, c.power_flow));
        let r_load = self.r_load.to_bits();
        let leading = without_external(&xi.data.0[0]);
        let mut remaining = h;
        let mut switched = false;
        let mut pieces_done = 0.0;
        // A guarded piece taken again in scans: how many are left, their
        // length, and whether the guarded piece was the step's last.
        let (mut split, mut split_length, mut split_last) = (0usize, 0.0, false);
        // Bounded by the pieces of a step: a scan length or a switch each.
        for _ in 0..1_000_000 {
            let regime = self.regime;
            if !self.cache.find_regime(regime, r_load) {
                self.new_regime_data(&self.kept(), regime);
            }
            let scan = self.cache.regime().scan;
            // The step is in equal pieces of at most `GUARDED` scans, one
            // length a regime step after step; after a switch what is left
            // of the step is in such pieces too, and the rest shorter than
            // one is expanded afresh. A switch is located on the piece's
            // Taylor expansion. Most regimes' scans are longer than a step:
            // no division then (and `ceil` is a call on x86-64's baseline).
            let (pieces, unit) = if h <= GUARDED * scan {
                (1.0, h)
            } else {
                let pieces = (h / (GUARDED * scan)).ceil();
                (pieces, h / pieces)
            };
            let (length, cached, last) = if split > 0 {
                split -= 1;
                (split_length, true, split_last && split == 0)
            } else if switched {
                let length = remaining.min(unit);
                (length, length == unit, length == remaining)
            } else {
                pieces_done += 1.0;
                (unit, true, pieces_done >= pieces)
            };
            let outcome = if cached {
                let slot = match self.hinted_piece(length, !leading) {
                    Some(slot) => slot,
                    None => self.looked_up_piece(&self.kept(), regime, length, !leading),
                };
                let (end, integrals) = apply_lanes(self.cache.piece(slot), coil, power_flow, &xi);
                let d = self.cache.regime();
                // Without the external input (whose entries then stay zero
                // through the step) the exits over the leading entries only.
                let exit = if leading {
                    any_exit_first::<LEAD>(d, &end)
                } else {
                    any_exit(d, &end)
                };
                if !exit {
                    let turn = || {
                        if leading {
                            turns_back::<LEAD>(d, &xi, &end)
                        } else {
                            turns_back::<N>(d, &xi, &end)
                        }
                    };
                    if length > d.scan && turn() {
                        // An exit may cross and return within: the piece
                        // again, in scans.
                        let count = (length / d.scan).ceil();
                        (split, split_length, split_last) = (count as usize, length / count, last);
                        continue;
                    }
                    // The common case, without building an outcome.
                    self.accumulate(&xi, &end, length, integrals);
                    xi = end;
                    remaining -= length;
                    if last {
                        break;
                    }
                    continue;
                }
                let c = self.kept();
                let (d, e) = self.cache.march_parts();
                match march(d, &c, &xi, length, Some(&end), e) {
                    Some(outcome) => outcome,
                    None => self
                        .ladder(&c, &xi, length)
                        .unwrap_or_else(|| self.exponential_piece(&c, &xi, length, Some((end, integrals)))),
                }
            } else {
                let c = self.kept();
                let (d, e) = self.cache.march_parts();
                match march(d, &c, &xi, length, None, e) {
                    Some(outcome) => outcome,
                    None => self
                        .ladder(&c, &xi, length)
                        .unwrap_or_else(|| self.exponential_piece(&c, &xi, length, None)),
                }
            };
            match outcome {
                Outcome::Through { end, integrals } => {
                    self.accumulate(&xi, &end, length, integrals);
                    xi = end;
                    remaining -= length;
                    if last {
                        break;
                    }
                }
                Outcome::Exit {
                    exit,
                    tau,
                    at,
                    integrals,
                } => {
                    self.accumulate(&xi, &at, tau, integrals);
                    xi = at;
                    remaining -= tau;
                    self.regime = self.switch(&self.kept(), exit, &xi);
                    if self.regime.slide == 0 {
                        xi[V] = 0.0;
                    }
                    if self.regime.conduct == 0 {
                        xi[I] = 0.0;
                    }
                    self.switches += 1;
                    switched = true;
                    split = 0;
                }
            }
            if remaining <= 1e-15 * h {
                break;
            }
        }
        self.time += h;
        self.phase = Some(Phase {
            time: self.time,
            sin: xi[S],
            cos: xi[C],
        });
        self.z = xi[Z];
        self.v = xi[V];
        self.current = xi[I];
        self.v_base = xi[YV];
        // The rates hold over one step, as in the linear stepper.
        self.a_base = [xi[A], 0.0, 0.0];
    }

    /// `regime`'s [`Accrual`]: the energies of docs/model-notes.md, Sect. 9
    /// ("Energies").
    fn accrual(&self, c: &Coefficients, r: Regime) -> Accrual {
        let mut a = Accrual::default();
        let inductive = c.l_coil > 0.0;
        if r.slide != 0 {
            a.sliding = true;
            a.friction[0] = self.ext.f_c;
            a.friction[1] = self.ext.c_v;
        }
        if r.stop != 0 {
            if r.clipped {
                a.clipped_at = Some(f64::from(r.stop) * self.ext.stroke_max);
            } else {
                a.stop_v2 = self.ext.c_stop;
            }
        }
        let (k, d, chi, g) = (c.emf, c.threshold, f64::from(r.conduct), c.conductance);
        if c.power_flow && r.slide != 0 {
            // The transmission's loss: F_t z' less the generator's k_t k_g I z' / d
            // and the rotating parts' power (J_m k_g^2 + J_g + J_b) z' z'' / d^2.
            let (m_r, k_r) = Self::transmission(c, r);
            a.transmission = true;
            a.friction[2] = m_r - c.m - (c.motor_inertance + c.screw_inertance);
            a.friction[3] = k_r - c.force_per_current;
            if inductive {
                a.vi[0] = 1.0;
            } else if r.conduct != 0 {
                // I = (K v - D chi) / R.
                a.vi[1] = k * g;
                a.vi[2] = -d * chi * g;
            }
        }
        if r.conduct != 0 && (r.slide != 0 || inductive) {
            a.conducting = true;
            if inductive {
                // L dI = K dz - D chi tau - R integral I.
                a.i2[0] = 1.0;
                a.i_abs = [chi * k * g, -d * g, -chi * c.l_coil * g];
            } else {
                // I = (K v - D chi) / R: integral I^2 and |I| from v^2, dz and tau.
                a.i2[1] = k * k * g * g;
                a.i2[2] = -2.0 * k * d * chi * g * g;
                a.i2[3] = d * d * g * g;
                a.i_abs = [chi * k * g, -d * g, 0.0];
            }
            a.internal = self.params.r_int;
            match self.ext.load_type {
                0 => a.load = self.r_load,
                1 => {
                    a.load = self.r_load;
                    a.diode = 2.0 * self.ext.v_d;
                }
                _ => {
                    a.diode = 2.0 * self.ext.v_d;
                    a.bat = [self.ext.v_bat, self.ext.r_bat];
                }
            }
        }
        a.takes_v2 = [a.friction[1], a.stop_v2, a.i2[1], a.vi[1]].iter().any(|&f| f != 0.0);
        a
    }

    /// Adds the energies of a piece of length `tau` in the current regime
    /// (the cache's, whose [`Accrual`] it takes), given its integrals of
    /// `v^2`, `I^2`, the base's power and `v I`.
    #[inline(always)]
    fn accumulate(&mut self, start: &Vec10, end: &Vec10, tau: f64, integrals: [f64; 4]) {
        let [v2, i2_state, e_in, vi_state] = integrals;
        let a = &self.cache.regime().accrual;
        let (dz, z0, z1) = (end[Z] - start[Z], start[Z], end[Z]);
        let (v0, v1) = (start[V], end[V]);
        let di = end[I] - start[I];
        let e = &mut self.energies;
        e.e_in += e_in;
        // Branches on the regime's kind, which recurs piece after piece.
        if a.sliding {
            e.e_friction += a.friction[0] * dz.abs() + a.friction[1] * v2;
            if a.transmission {
                let vi = a.vi[0] * vi_state + a.vi[1] * v2 + a.vi[2] * dz;
                e.e_friction += a.friction[2] * 0.5 * (v1 * v1 - v0 * v0) + a.friction[3] * vi;
            }
        }
        if a.stop_v2 != 0.0 {
            e.e_stop += a.stop_v2 * v2;
        }
        if let Some(edge) = a.clipped_at {
            // The clipped stop loses the spring energy it does not return.
            let (over0, over1) = (z0 - edge, z1 - edge);
            e.e_stop -= 0.5 * self.ext.k_stop * (over1 * over1 - over0 * over0);
        }
        if a.conducting {
            let i2 = a.i2[0] * i2_state + a.i2[1] * v2 + a.i2[2] * dz + a.i2[3] * tau;
            let i_abs = a.i_abs[0] * dz + a.i_abs[1] * tau + a.i_abs[2] * di;
            e.e_int += a.internal * i2;
            e.e_load += a.load * i2;
            e.e_diode += a.diode * i_abs;
            e.e_bat += a.bat[0] * i_abs + a.bat[1] * i2;
        }
    }

    /// Steps from `self.time` to `t_end` with steps of at most `max_step`.
    pub fn advance_to(&mut self, t_end: f64, max_step: f64) {
        while t_end - self.time > 1e-12 * t_end.abs().max(1.0) {
            let h = (t_end - self.time).min(max_step);
            self.step(h);
        }
    }

    /// The sum of every dissipated, delivered and stored energy less the
    /// stored energy at the start: equals `e_in` when the balance holds.
    pub fn balance(&self, stored_at_start: f64) -> f64 {
        let e = &self.energies;
        e.e_load + e.e_int + e.e_friction + e.e_stop + e.e_diode + e.e_bat + self.stored_energy() - stored_at_start
    }
}

/// Van Loan's Gram matrices (by integral) as a piece's forms.
fn gram_forms(grams: &[Mat; 4], forms: &mut [[f64; 4]; PAIRS]) {
    for j in 0..N {
        for i in 0..=j {
            for (lane, &k) in LANES.iter().enumerate() {
                let g = &grams[k];
                forms[pair(i, j)][lane] = if i == j { g[(i, i)] } else { g[(i, j)] + g[(j, i)] };
            }
        }
    }
}

/// The end state and the integrals (as [`ExtendedHarvester::integrals`]) of
/// a cached piece from `xi`: `phi xi` and the Gram matrices' forms,
/// skipping the entries that are zero and stay so (the external input's;
/// the current's without a coil or while the bridge blocks) and the coil's
/// forms where there is no current.
/// Every piece is applied here, cached or rebuilt alike: the same bits.
fn apply(piece: &Piece, c: &Coefficients, xi: &Vec10) -> (Vec10, [f64; 4]) {
    apply_lanes(piece, c.l_coil > 0.0, c.power_flow, xi)
}

/// [`apply`] with the coefficients it takes: whether there is a coil, and
/// efficiency model 1. Inlined into the step, whose common path it is.
#[inline(always)]
fn apply_lanes(piece: &Piece, coil: bool, power_flow: bool, xi: &Vec10) -> (Vec10, [f64; 4]) {
    let x = &xi.data.0[0];
    let external = !without_external(x);
    // The current's row of the matrix is zero: from 0 it stays 0, and rows
    // up to `LEAD` keep the vectors' pairs whole.
    let no_current = x[I] == 0.0 && !piece.current_moves;
    // Without a coil the current's integrals are the rod's (`accumulate`).
    let coil_forms = coil && !no_current;
    // `z' I` is the power flow's only.
    match (external, no_current, coil_forms, power_flow) {
        (false, true, _, _) => apply_leading::<I, LEAD, 2>(piece, x),
        (false, false, false, _) => apply_leading::<LEAD, LEAD, 2>(piece, x),
        (false, false, true, false) => apply_leading::<LEAD, LEAD, 3>(piece, x),
        (false, false, true, true) => apply_leading::<LEAD, LEAD, 4>(piece, x),
        (true, _, false, _) => apply_leading::<N, N, 2>(piece, x),
        (true, _, true, _) => apply_leading::<N, N, 4>(piece, x),
    }
}

/// [`apply`] to a state whose entries from `COLUMNS` on are zero, for the
/// rows below `ROWS` (from such a state the others stay zero: the external
/// input's block does not depend on the rest) and the first `L` lanes of
/// the forms: fixed-length loops on plain arrays, which the compiler
/// unrolls and vectorizes (nalgebra's iterators cost more than the
/// arithmetic here).
fn apply_leading<const COLUMNS: usize, const ROWS: usize, const L: usize>(
    piece: &Piece,
    x: &[f64; N],
) -> (Vec10, [f64; 4]) {
    let end = leading_product::<COLUMNS, ROWS>(&piece.phi, x);
    let mut sums = [0.0; L];
    for j in 0..COLUMNS {
        for i in 0..=j {
            let product = x[i] * x[j];
            let weights = &piece.forms[pair(i, j)];
            for lane in 0..L {
                sums[lane] += weights[lane] * product;
            }
        }
    }
    let mut integrals = [0.0; 4];
    for (lane, &sum) in sums.iter().enumerate() {
        integrals[LANES[lane]] = sum;
    }
    (vector(end), integrals)
}

/// The state from its entries, in place (nalgebra's conversions copy
/// through uninitialized storage).
fn vector(x: [f64; N]) -> Vec10 {
    Vec10::from_array_storage(nalgebra::ArrayStorage([x]))
}

/// `g . x` on plain arrays (nalgebra's product of a row and a column goes
/// through its general matrix product).
fn row_dot(g: &Row, x: &Vec10) -> f64 {
    row_dot_first::<N>(g, x)
}

/// [`row_dot`], over the leading entries only where `leading` (the state
/// without the external input, whose entries stay zero): the same bits.
#[inline(always)]
fn row_dot_if_leading(g: &Row, x: &Vec10, leading: bool) -> f64 {
    if leading {
        row_dot_first::<LEAD>(g, x)
    } else {
        row_dot(g, x)
    }
}

/// [`row_dot`] over the first `K` entries: the same bits where the others
/// of `x` are zero (each adds a zero to the sum).
#[inline(always)]
fn row_dot_first<const K: usize>(g: &Row, x: &Vec10) -> f64 {
    let (g, x) = (&g.data.0, &x.data.0[0]);
    (0..K).map(|i| g[i][0] * x[i]).sum()
}

/// The matrix `scale (a^T b + b^T a) / 2` of a quadratic form as the rows it
/// pairs: of rank two at most, which [`van_loan`] multiplies by without a
/// product of matrices.
type Pairing = (Row, Row, f64);

/// `(a^T b + b^T a) / 2`.
fn symmetric(a: &Row, b: &Row) -> Mat {
    (a.transpose() * b + b.transpose() * a) * 0.5
}

/// Length of a scanning piece: a twentieth of a radian at the fastest rate of `m`.
fn scan_length(m: &Mat) -> f64 {
    // The stroke's pulsation sqrt(stiffness / m_eq) and the excitation's
    // bound how fast an exit function turns back. Damping (mechanical, or the
    // coil's R / L) only makes it monotone faster: not scanned for.
    let rate = (m[(V, Z)].abs().sqrt()).max(m[(S, C)].abs()).max(1e-3);
    0.05 / rate
}

/// How many scans a guarded piece spans. Over a scan an exit that holds at
/// neither end may still cross and return if it turns back by a graze of
/// `(0.05 rad)^2 / 8` of its swing; a guarded piece is taken again in scans
/// where an exit's rate falls from > 0 to < 0 (it turns back within), so
/// that only a graze between two turns within `0.15 rad` passes, of order
/// `(0.15 rad)^3 / 12`: as small.
const GUARDED: f64 = 3.0;

/// Whether an exit's rate `g M xi` falls from > 0 at `start` to < 0 at
/// `end`: `g` has a maximum between them.
fn turns_back<const K: usize>(d: &RegimeData, start: &Vec10, end: &Vec10) -> bool {
    d.rates[..d.exits.len]
        .iter()
        .any(|r| row_dot_first::<K>(r, start) > 0.0 && row_dot_first::<K>(r, end) < 0.0)
}

/// Whether an exit holds at `x`: the regime is left.
#[inline(always)]
fn any_exit(d: &RegimeData, x: &Vec10) -> bool {
    any_exit_first::<N>(d, x)
}

/// [`any_exit`] for a state whose entries from `K` on are zero.
#[inline(always)]
fn any_exit_first<const K: usize>(d: &RegimeData, x: &Vec10) -> bool {
    d.exits.iter().any(|(_, g)| row_dot_first::<K>(g, x) > 0.0)
}

/// Where `g . xi(tau)` crosses 0 upwards in `(0, length]`, given that it is
/// <= 0 at 0 and > 0 at `length` (`end`): a time within 1e-13 s after the
/// crossing, where `g` is > 0, and the state there. [`bracket`]'s Newton
/// iteration on the exact solution (`d/dtau g . xi = g . M xi`), in time
/// scaled to the piece.
fn locate(m: &Mat, xi: &Vec10, g: &Row, length: f64, end: &Vec10) -> (f64, Vec10) {
    const WIDTH: f64 = 1e-13;
    // The state at the last time tried (whose rate is asked next), and at
    // the last time past the crossing.
    let last = std::cell::Cell::new((f64::NAN, *end));
    let mut at_hi = *end;
    let value = |s: f64| {
        let x = exp(m, length * s) * xi;
        last.set((s, x));
        let gt = (g * x)[0];
        if gt > 0.0 {
            at_hi = x;
        }
        gt
    };
    let rate = |s: f64| {
        let x = match last.get() {
            (at, x) if at == s => x,
            _ => exp(m, length * s) * xi,
        };
        length * (g * (m * x))[0]
    };
    let hi = bracket((g * xi)[0], (g * end)[0], WIDTH / length, None, value, rate);
    (hi * length, at_hi)
}

/// Truncation of a Taylor expansion, relative to the state in the balanced
/// norm: below the rounding of the exponential it replaces.
const TAYLOR_TOLERANCE: f64 = 1e-17;
/// Longest sub-interval of an expansion, as `|B| h` (`B` the balanced
/// matrix): then `MAX_TERMS` terms reach the tolerance (`e^1.5 1.5^24 / 24!
/// = 1.2e-19`). One sub-interval of a coil's piece (`|B| h` about 1.5 at 1
/// ms) rather than two takes fewer terms in all; longer ones, with more
/// terms, cost more for every expansion's fixed-length arrays.
const TAYLOR_REACH: f64 = 1.5;
const MAX_TERMS: usize = 24;
/// `1 / (d + 1)`: the series' factors without a division each.
const RECIPROCALS: [f64; 2 * MAX_TERMS] = {
    let mut r = [0.0; 2 * MAX_TERMS];
    let mut d = 0;
    while d < 2 * MAX_TERMS {
        r[d] = 1.0 / (d + 1) as f64;
        d += 1;
    }
    r
};
/// `a_k theta^k` for the first `n` coefficients.
fn powers(a: &[f64; MAX_TERMS], theta: f64, n: usize) -> [f64; MAX_TERMS] {
    let mut out = [0.0; MAX_TERMS];
    let mut power = 1.0;
    for (o, &ak) in out[..n].iter_mut().zip(a) {
        *o = ak * power;
        power *= theta;
    }
    out
}

/// Stiffer pieces (the coil's `R / L` into the resistor) than this many
/// sub-intervals are left to the exponentials.
const MAX_SUBINTERVALS: usize = 4;

/// `M x` over the first `COLUMNS` columns (`x`'s entries from there on
/// zero) and `ROWS` rows (the others zero, or left so), `M` by columns: dense
/// over the leading block, which the compiler vectorizes (a third of the
/// instructions of the matrix's 20-odd nonzero entries taken one by one).
// Inlined into each piece's hot loop: called out of line it costs 2 % a step.
#[inline(always)]
fn leading_product<const COLUMNS: usize, const ROWS: usize>(columns: &[[f64; N]; N], x: &[f64; N]) -> [f64; N] {
    let mut y = [0.0; N];
    for (column, &xj) in columns[..COLUMNS].iter().zip(&x[..COLUMNS]) {
        for i in 0..ROWS {
            y[i] += column[i] * xj;
        }
    }
    y
}

/// The external input's entries are all zero: from such a state they stay
/// so (its block does not depend on the rest), and only the leading `LEAD`
/// entries move.
#[inline(always)]
fn without_external(x: &[f64; N]) -> bool {
    x[LEAD..].iter().all(|&xj| xj == 0.0)
}

/// `M x scale`, the next term of a Taylor series from the last
/// (`scale = h / k`), for a state whose entries from `K` on are zero.
#[inline(always)]
fn next_term<const K: usize>(columns: &[[f64; N]; N], layout: &Layout, x: &[f64; N], scale: f64) -> [f64; N] {
    let Layout::Regime { current, rows } = layout else {
        return dense_term::<K>(columns, x, scale);
    };
    // The dense product's sums row by row, in its order, without the
    // zeros: the same values.
    let (mut v, mut i) = (0.0, 0.0);
    for ((&vj, &ij), &xj) in rows.v[..K].iter().zip(&rows.i[..K]).zip(&x[..K]) {
        v += vj * xj;
        i += ij * xj;
    }
    let mut y = [0.0; N];
    y[Z] = rows.singles[0] * x[V] * scale;
    y[V] = v * scale;
    y[S] = rows.singles[1] * x[C] * scale;
    y[C] = rows.singles[2] * x[S] * scale;
    if *current {
        y[I] = i * scale;
    }
    if K > LEAD {
        y[YV] = rows.singles[3] * x[A] * scale;
        y[A] = rows.singles[4] * x[A1] * scale;
        y[A1] = rows.singles[5] * x[A2] * scale;
    }
    y
}

/// `x.exp()` where a call must not be made on both sides of a branch (the
/// compiler takes `exp` for free of side effects and calls it before it
/// knows which side is taken).
#[cold]
#[inline(never)]
fn exp_out_of_line(x: f64) -> f64 {
    x.exp()
}

/// [`next_term`] of a matrix in no particular layout: out of line, so that
/// a march does not hoist (and spill) the whole matrix's loads for the
/// regimes' layout, which reads its rows only.
#[inline(never)]
fn dense_term<const K: usize>(columns: &[[f64; N]; N], x: &[f64; N], scale: f64) -> [f64; N] {
    let mut y = leading_product::<K, K>(columns, x);
    for yi in &mut y[..K] {
        *yi *= scale;
    }
    y
}

/// A matrix's entries in the regimes' layout by rows ([`Layout::Regime`]):
/// the acceleration's and the current's rows whole, and the one entry of
/// the rows of `z`, `S`, `C`, `y'`, `a` and `a'`, in that order: loads in
/// a Taylor term's order rather than a column apart.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Rows {
    v: [f64; N],
    i: [f64; N],
    singles: [f64; 6],
}

/// Where a matrix's nonzero entries may be.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "kept once per regime and passed by reference: the rows are what a Taylor term reads"
)]
enum Layout {
    /// Anywhere.
    Dense,
    /// As in every regime's matrix ([`ExtendedHarvester::matrix`]):
    /// the acceleration's row, the current's (if `current`), and one entry
    /// in the rows of `z`, the excitation's sine and cosine and the external
    /// input's, whose derivatives are other entries. A Taylor term then
    /// takes about half the dense product's multiplications.
    Regime { current: bool, rows: Rows },
}

impl Layout {
    fn of(m: &Mat) -> Self {
        // The one entry a row may hold, if any; `None`: the whole row.
        let single = |i: usize| match i {
            Z => Some(Some(V)),
            S => Some(Some(C)),
            C => Some(Some(S)),
            YV => Some(Some(A)),
            A => Some(Some(A1)),
            A1 => Some(Some(A2)),
            ONE | A2 => Some(None),
            _ => None,
        };
        let fits = (0..N).all(|i| match single(i) {
            Some(only) => (0..N).all(|j| m[(i, j)] == 0.0 || only == Some(j)),
            None => i == V || i == I,
        });
        if fits {
            Layout::Regime {
                current: (0..N).any(|j| m[(I, j)] != 0.0),
                rows: Rows {
                    v: std::array::from_fn(|j| m[(V, j)]),
                    i: std::array::from_fn(|j| m[(I, j)]),
                    singles: [m[(Z, V)], m[(S, C)], m[(C, S)], m[(YV, A)], m[(A, A1)], m[(A1, A2)]],
                },
            }
        } else {
            Layout::Dense
        }
    }
}

/// The infinity norm of `D^-1 M D`, `d` the diagonal of `D`, the [`balance`]
/// of `M`: a bound of the rate at which the solution turns, in a norm that
/// weighs each state by its own scale, for the Taylor expansion's remainder.
fn balanced_norm(m: &Mat, d: &[f64; N]) -> f64 {
    (0..N)
        .map(|i| (0..N).map(|j| m[(i, j)].abs() * d[j] / d[i]).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The diagonal `D` (of powers of 2, so that scaling by it is exact) that
/// balances the rows of `D^-1 M D` against its columns (Parlett and Reinsch).
fn balance<const D: usize>(m: &SMatrix<f64, D, D>) -> [f64; D] {
    let mut d = [1.0f64; D];
    for _ in 0..30 {
        let mut changed = false;
        for i in 0..D {
            let (mut column, mut row) = (0.0, 0.0);
            for j in (0..D).filter(|&j| j != i) {
                column += m[(j, i)].abs() * d[i] / d[j];
                row += m[(i, j)].abs() * d[j] / d[i];
            }
            if column == 0.0 || row == 0.0 || !(column + row).is_finite() {
                continue;
            }
            let f = (0.5 * (row / column).log2()).round().exp2();
            if column * f + row / f < 0.95 * (column + row) {
                d[i] *= f;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    d
}

/// The exact solution over a sub-interval of length `h` from `xi` as its
/// Taylor polynomial in `theta = t / h`: `xi(theta h) = sum_k p_k theta^k`,
/// `p_k = (M h)^k xi / k!`, to the terms whose remainder is below
/// [`TAYLOR_TOLERANCE`] of the state, in the balanced norm: bounded before
/// by `(|B| h)^n / n! exp(|B| h)`, or after by `|p_n| r / (1 - r)`, `r = |B| h
/// / (n + 1)` (each term is at most `r` of the last from there on), which
/// stops where the state moves more slowly than `|B|` allows (about 10
/// terms instead of 23 for a coil's piece behind the battery).
#[derive(Debug)]
struct Expansion {
    p: [[f64; N]; MAX_TERMS],
    len: usize,
    /// Without the external input: every term's entries from `LEAD` on are
    /// zero, and the sums below skip them (the same bits).
    leading: bool,
}

impl Default for Expansion {
    fn default() -> Self {
        Self::empty()
    }
}

impl Expansion {
    /// No terms: storage for [`Expansion::expand`], which a march reuses
    /// for its sub-intervals (an expansion is 1.6 kB: returned by value it
    /// would be copied).
    fn empty() -> Self {
        Self {
            p: [[0.0; N]; MAX_TERMS],
            len: 0,
            leading: false,
        }
    }

    /// The expansion from `xi` over `h` in place of the last.
    fn expand(&mut self, m: &Mat, layout: &Layout, norm: f64, weights: &[f64; N], xi: &Vec10, h: f64) {
        // Where `|B| h` is small the bound before is about as tight: the
        // loop without the check after then.
        if norm * h > 0.25 {
            self.expand_checked::<true>(m, layout, norm, weights, xi, h);
        } else {
            self.expand_checked::<false>(m, layout, norm, weights, xi, h);
        }
    }

    /// [`Expansion::expand`], the remainder checked after each term too if
    /// `AFTER`.
    fn expand_checked<const AFTER: bool>(
        &mut self,
        m: &Mat,
        layout: &Layout,
        norm: f64,
        weights: &[f64; N],
        xi: &Vec10,
        h: f64,
    ) {
        let columns = &m.data.0;
        let leading = without_external(&xi.data.0[0]);
        self.leading = leading;
        let entries = if leading { LEAD } else { N };
        // `f64::max` takes care of NaN in a few instructions more than the
        // comparison, which a NaN fails just as well (the size stays).
        let size = |x: &[f64; N]| {
            (0..entries).fold(0.0, |size, i| {
                let entry = x[i].abs() * weights[i];
                if entry > size { entry } else { size }
            })
        };
        let x = norm * h;
        // `e^x` bounds the remainder's factor; within a march's reach
        // (`x <= TAYLOR_REACH`) so does `1 + x + x^2`, without a call.
        let bound = if x <= TAYLOR_REACH {
            1.0 + x + x * x
        } else {
            exp_out_of_line(x)
        };
        self.p[0] = xi.data.0[0];
        self.len = 1;
        let tolerance = if AFTER {
            TAYLOR_TOLERANCE * size(&self.p[0])
        } else {
            0.0
        };
        // `x^n / n!` for the next `n`.
        let mut remainder = x;
        while self.len < MAX_TERMS && remainder * bound > TAYLOR_TOLERANCE {
            let (last, scale) = (&self.p[self.len - 1], h * RECIPROCALS[self.len - 1]);
            self.p[self.len] = if leading {
                next_term::<LEAD>(columns, layout, last, scale)
            } else {
                next_term::<N>(columns, layout, last, scale)
            };
            self.len += 1;
            remainder *= x * RECIPROCALS[self.len - 1];
            if AFTER {
                let r = x * RECIPROCALS[self.len - 1];
                if r < 0.5 && size(&self.p[self.len - 1]) * r / (1.0 - r) <= tolerance {
                    break;
                }
            }
        }
    }

    /// The state at `theta`, by Horner's rule.
    fn at(&self, theta: f64) -> Vec10 {
        if self.leading {
            self.at_first::<LEAD>(theta)
        } else {
            self.at_first::<N>(theta)
        }
    }

    fn at_first<const K: usize>(&self, theta: f64) -> Vec10 {
        let mut x = self.p[self.len - 1];
        for p in self.p[..self.len - 1].iter().rev() {
            for i in 0..K {
                x[i] = x[i] * theta + p[i];
            }
        }
        vector(x)
    }

    /// The state at `theta` and `xi(theta h) - xi(0)` ([`Expansion::change`]),
    /// the state as the start plus the change: the same bits as
    /// [`Expansion::at`]'s, whose Horner steps before the constant term are
    /// the change's times `theta` (`fl(fl(y theta) + p) theta` both ways),
    /// for one pass where both are wanted.
    fn at_and_change(&self, theta: f64) -> (Vec10, [f64; N]) {
        let change = self.change(theta);
        let mut x = self.p[0];
        for (x, dx) in x.iter_mut().zip(&change) {
            *x += dx;
        }
        (vector(x), change)
    }

    /// `xi(theta h) - xi(0)`, by Horner's rule without the constant term:
    /// rounded relative to the increment, not to the state.
    fn change(&self, theta: f64) -> [f64; N] {
        if self.leading {
            self.change_first::<LEAD>(theta)
        } else {
            self.change_first::<N>(theta)
        }
    }

    fn change_first<const K: usize>(&self, theta: f64) -> [f64; N] {
        let mut x = [0.0; N];
        for p in self.p[1..self.len].iter().rev() {
            for i in 0..K {
                x[i] = (x[i] + p[i]) * theta;
            }
        }
        x
    }

    /// The coefficients of `g . xi(theta h)`.
    fn along(&self, g: &Row) -> [f64; MAX_TERMS] {
        if self.leading {
            self.along_first::<LEAD>(g)
        } else {
            self.along_first::<N>(g)
        }
    }

    fn along_first<const K: usize>(&self, g: &Row) -> [f64; MAX_TERMS] {
        let mut c = [0.0; MAX_TERMS];
        for (ck, p) in c.iter_mut().zip(&self.p[..self.len]) {
            *ck = (0..K).map(|i| g[i] * p[i]).sum();
        }
        c
    }

    /// `integral_0^(theta h) (a . xi)(b . xi) dt` from the coefficients of
    /// both: `theta h sum_j a_j theta^j sum_k b_k theta^k / (j+k+1)`, each
    /// inner sum a product of contiguous slices (which the compiler
    /// vectorizes), the smallest terms first.
    fn product_integral(&self, a: &[f64; MAX_TERMS], b: &[f64; MAX_TERMS], theta: f64, h: f64) -> f64 {
        let n = self.len;
        let (a, b) = (powers(a, theta, n), powers(b, theta, n));
        let mut sum = 0.0;
        for j in (0..n).rev() {
            let inner: f64 = b[..n]
                .iter()
                .zip(&RECIPROCALS[j..j + n])
                .rev()
                .map(|(b, r)| b * r)
                .sum();
            sum += a[j] * inner;
        }
        sum * theta * h
    }

    /// As [`Expansion::product_integral`] with `b = a`: each pair once.
    fn square_integral(&self, a: &[f64; MAX_TERMS], theta: f64, h: f64) -> f64 {
        let n = self.len;
        let a = powers(a, theta, n);
        let mut sum = 0.0;
        for j in (0..n).rev() {
            let off: f64 = a[j + 1..n]
                .iter()
                .zip(&RECIPROCALS[2 * j + 1..j + n])
                .rev()
                .map(|(a, r)| a * r)
                .sum();
            sum += a[j] * (a[j] * RECIPROCALS[2 * j] + 2.0 * off);
        }
        sum * theta * h
    }

    /// The integrals of [`ExtendedHarvester::integrals`] up to `theta`;
    /// `v^2`'s only where `v2` (the regime's energies take it), else 0.
    fn integrals(&self, c: &Coefficients, v2: bool, theta: f64, h: f64) -> [f64; 4] {
        let coil = c.l_coil > 0.0;
        let n = self.len;
        let component = |k: usize| {
            let mut a = [0.0; MAX_TERMS];
            for (ak, p) in a.iter_mut().zip(&self.p[..n]) {
                *ak = p[k];
            }
            a
        };
        // A stuck rod's velocity, a blocking bridge's current: zero series.
        let moves = |k: usize| self.p[..n].iter().any(|p| p[k] != 0.0);
        let v = component(V);
        let current = coil && moves(I);
        let i = if current { component(I) } else { [0.0; MAX_TERMS] };
        let v2 = if v2 && moves(V) {
            self.square_integral(&v, theta, h)
        } else {
            0.0
        };
        let i2 = if current {
            self.square_integral(&i, theta, h)
        } else {
            0.0
        };
        // The base's power `m x_body'' y'` with the body's acceleration the
        // rate of its velocity `z' + y'` (the regime's row of z'' is the
        // matrix's): the series of two entries and of their rate, not of
        // rows across the state.
        let (mut base, mut body_rate) = ([0.0; MAX_TERMS], [0.0; MAX_TERMS]);
        for (b, p) in base.iter_mut().zip(&self.p[..n]) {
            *b = c.amplitude * c.w * p[C] + p[YV];
        }
        let per_second = 1.0 / h;
        for k in 1..n {
            body_rate[k - 1] = k as f64 * per_second * (v[k] + base[k]);
        }
        let e_in = c.m * self.product_integral(&body_rate, &base, theta, h);
        let vi = if current && c.power_flow {
            self.product_integral(&v, &i, theta, h)
        } else {
            0.0
        };
        [v2, i2, e_in, vi]
    }

    /// Where `g . xi` crosses 0 upwards in `(0, 1]` (as [`locate`], in
    /// `theta`, to `width`), given `g . at_one > 0` for the state `at_one`
    /// at 1. Newton's method on the polynomial, each iterate judged on the
    /// state itself, so that `g` is > 0 at the time returned. With the
    /// state there its change ([`Expansion::at_and_change`]), unless it is
    /// `at_one`.
    fn locate(&self, g: &Row, width: f64, at_one: &Vec10) -> (f64, Vec10, Option<[f64; N]>) {
        let dot = |g: &Row, x: &Vec10| row_dot_if_leading(g, x, self.leading);
        let c = self.along(g);
        let (g0, g1) = (c[0], dot(g, at_one));
        // The derivative's coefficients, once.
        let mut derivative = [0.0; MAX_TERMS];
        for k in 1..self.len {
            derivative[k - 1] = k as f64 * c[k];
        }
        let rate = |t: f64| {
            let mut r = 0.0;
            for k in (0..self.len - 1).rev() {
                r = r * t + derivative[k];
            }
            r
        };
        // On the scalar polynomial first (a tenth of the work), then checked
        // on the state; should rounding make them disagree, on the state.
        let scalar = |t: f64| {
            let mut r = 0.0;
            for k in (0..self.len).rev() {
                r = r * t + c[k];
            }
            r
        };
        let hi = bracket(g0, g1, width, None, scalar, rate);
        if hi < 1.0 {
            let (x, change) = self.at_and_change(hi);
            if dot(g, &x) > 0.0 {
                return (hi, x, Some(change));
            }
        }
        // From the scalar's crossing, a width or two from the state's.
        let hi = bracket(g0, g1, width, Some(hi), |t| dot(g, &self.at(t)), rate);
        if hi < 1.0 {
            let (x, change) = self.at_and_change(hi);
            (hi, x, Some(change))
        } else {
            (hi, *at_one, None)
        }
    }
}

/// The end of a bracket of `width` in `(0, 1]` about the upward crossing of
/// `value` (<= 0 at 0, `g0`, and > 0 at 1, `g1`), where `value` is > 0 (or
/// 1): Newton's method with `rate` from `start` (else the chord's root),
/// kept inside the bracket by bisection, and once converged closed by
/// probing just across the root.
fn bracket(
    g0: f64,
    g1: f64,
    width: f64,
    start: Option<f64>,
    mut value: impl FnMut(f64) -> f64,
    rate: impl Fn(f64) -> f64,
) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut t = start.unwrap_or((-g0) / (g1 - g0)).clamp(0.0, 1.0);
    for _ in 0..200 {
        if hi - lo <= width {
            break;
        }
        let gt = value(t);
        if gt > 0.0 {
            hi = t;
        } else {
            lo = t;
        }
        let next = t - gt / rate(t);
        t = if (next - t).abs() < 0.5 * width {
            if gt > 0.0 {
                (t - 0.9 * width).max(lo)
            } else {
                (t + 0.9 * width).min(hi)
            }
        } else if next > lo && next < hi {
            next
        } else {
            0.5 * (lo + hi)
        };
        if t <= lo || t >= hi {
            t = 0.5 * (lo + hi);
        }
    }
    hi
}

/// Adds a piece's integrals to those before it.
fn add(total: &mut [f64; 4], part: [f64; 4]) {
    for (t, p) in total.iter_mut().zip(part) {
        *t += p;
    }
}

/// How a piece ended: through to its length, or at an exit.
enum Outcome {
    Through {
        end: Vec10,
        integrals: [f64; 4],
    },
    Exit {
        exit: Exit,
        tau: f64,
        at: Vec10,
        integrals: [f64; 4],
    },
}

impl Outcome {
    /// This piece's outcome as the end of a longer one, which had covered
    /// `done` seconds and integrals `before` when this piece began.
    fn after(self, done: f64, mut before: [f64; 4]) -> Self {
        match self {
            Self::Through { end, integrals } => {
                add(&mut before, integrals);
                Self::Through { end, integrals: before }
            }
            Self::Exit {
                exit,
                tau,
                at,
                integrals,
            } => {
                add(&mut before, integrals);
                Self::Exit {
                    exit,
                    tau: done + tau,
                    at,
                    integrals: before,
                }
            }
        }
    }
}

/// The piece of length `length` from `xi` in `d`'s regime by Taylor
/// expansions on equal sub-intervals, each exit watched at their ends; the
/// earliest crossing in the first sub-interval with one is the switch. Given
/// `end` (a cached piece's end state, outside the regime), the last
/// sub-interval ends there, and the exits that hold there crossed. `None`
/// when the regime is too stiff for a few sub-intervals.
fn march(
    d: &RegimeData,
    c: &Coefficients,
    xi: &Vec10,
    length: f64,
    end: Option<&Vec10>,
    e: &mut Expansion,
) -> Option<Outcome> {
    const WIDTH: f64 = 1e-13;
    // Sub-intervals of at most a scan, at whose ends the exits are watched.
    let count = (d.norm * length / TAYLOR_REACH).max(length / d.scan).ceil().max(1.0);
    // NaN (a non-finite state or matrix) too.
    if count.is_nan() || count > MAX_SUBINTERVALS as f64 {
        return None;
    }
    let count = count as usize;
    let h = length / count as f64;
    let mut x = *xi;
    let mut total = [0.0; 4];
    // Without the external input its entries stay zero: the leading ones
    // only for the exits, and the energies from the primitive where the
    // regime has one, on the increment the sub-intervals add up to; else
    // from the series.
    let leading = without_external(&xi.data.0[0]);
    let primitive = d.primitive.as_ref().filter(|_| leading);
    let mut change = [0.0; N];
    let mut add_change = |e: &Expansion, theta: f64, known: Option<[f64; N]>| {
        for (c, dc) in change.iter_mut().zip(known.unwrap_or_else(|| e.change(theta))) {
            *c += dc;
        }
    };
    for j in 0..count {
        e.expand(&d.matrix, &d.layout, d.norm, &d.weights, &x, h);
        // The last sub-interval ends at the cached piece's end where given:
        // exact, where the expansion's would only round differently. The
        // expansion's end with its change, for the primitive.
        let (x_end, end_change) = match end.filter(|_| j + 1 == count) {
            Some(end) => (*end, None),
            None => {
                let (x, change) = e.at_and_change(1.0);
                (x, Some(change))
            }
        };
        // The earliest crossing (the first of equals).
        let mut switch: Option<(Exit, f64, Vec10, Option<[f64; N]>)> = None;
        for (exit, g) in d.exits.iter() {
            if row_dot_if_leading(g, &x_end, leading) > 0.0 {
                let (theta, at, change) = e.locate(g, WIDTH / h, &x_end);
                if switch.as_ref().is_none_or(|s| theta < s.1) {
                    switch = Some((*exit, theta, at, change));
                }
            }
        }
        if let Some((exit, theta, at, at_change)) = switch {
            let tau = if theta == 1.0 && j + 1 == count {
                length
            } else {
                (j as f64 + theta) * h
            };
            let integrals = match primitive {
                Some(p) => {
                    add_change(e, theta, at_change);
                    p.integrals_for(c, &xi.data.0[0], &change, tau)
                }
                None => {
                    add(&mut total, e.integrals(c, d.accrual.takes_v2, theta, h));
                    total
                }
            };
            return Some(Outcome::Exit {
                exit,
                tau,
                at,
                integrals,
            });
        }
        match primitive {
            Some(_) => add_change(e, 1.0, end_change),
            None => add(&mut total, e.integrals(c, d.accrual.takes_v2, 1.0, h)),
        }
        x = x_end;
    }
    let integrals = match primitive {
        Some(p) => p.integrals_for(c, &xi.data.0[0], &change, length),
        None => total,
    };
    Some(Outcome::Through { end: x, integrals })
}

/// The pairs of the leading `LEAD` entries: the state without the external
/// input.
const LEAD_PAIRS: usize = LEAD * (LEAD + 1) / 2;

/// A square block of the leading entries, by rows.
type Block = [[f64; LEAD]; LEAD];

/// Longest time scale, s, of a [`Primitive`] kept (its forms' largest entry
/// over their integrand's, in the balanced norm): its integrals round to
/// about `1e-16` of that times the state's rates, relative; the regimes that
/// reach it are the undamped ones at or near a resonance, whose integrals
/// grow secularly (and which the expansions take).
const LONGEST_PRIMITIVE: f64 = 1e3;

/// A regime's energies in closed form, without the external input: for each
/// form `Q` (in [`LANES`] order) a `P` and a `K` with `M^T P + P M + K = Q`,
/// `K` a form that is constant along every solution (`M^T K + K M = 0`: the
/// excitation's `sin^2 + cos^2` and the constants' products), so that
/// `integral_0^tau x^T Q x = x(tau)^T P x(tau) - x(0)^T P x(0) + tau x(0)^T K
/// x(0)`. A piece's energies then cost two forms instead of the products of
/// its expansion's series. The difference is taken as `dx^T P (x(0) +
/// x(tau))` on the expansion's own increment `dx`, so that it rounds
/// relative to the increment and not to the state.
///
/// `P` exists where no two eigenvalues of the regime's dynamics (the rod's,
/// the coil's) add up to 0 and none meets the excitation's `0, +-i w`: a
/// damped regime. Built in the balanced coordinates of [`balance`], the
/// dynamic block by two Sylvester equations (as one linear system each),
/// the excitation's block in closed form; kept if its residual is at
/// rounding and its time scale below [`LONGEST_PRIMITIVE`].
#[derive(Clone, Copy, Debug)]
struct Primitive {
    /// `P`'s weights of the products `x_i x_j`, `i <= j`, in [`pair`] order
    /// (off the diagonal both triangles' entries), a lane per form, halved
    /// (for [`Primitive::integrals`]' products).
    p: [[f64; 4]; LEAD_PAIRS],
    /// `K`'s nonzero weights (of the excitation's few pairs) with their pairs.
    k: [(usize, usize, [f64; 4]); LEAD_PAIRS],
    k_len: usize,
}

impl Primitive {
    /// The primitive of the forms given (zero lanes for the others) in the
    /// regime of matrix `m`, [`balance`]d by `scales`; `None` where it does
    /// not exist or would round badly.
    fn new(m: &Mat, pairings: &[Option<Pairing>; 4], scales: &[f64; N]) -> Option<Self> {
        // Balanced, the sine and the cosine alike (their block stays a rotation).
        let mut d = [0.0; LEAD];
        d.copy_from_slice(&scales[..LEAD]);
        d[C] = d[S];
        let mut b: Block = [[0.0; LEAD]; LEAD];
        for (i, row) in b.iter_mut().enumerate() {
            for (j, bij) in row.iter_mut().enumerate() {
                *bij = m[(i, j)] * d[j] / d[i];
            }
        }
        // The excitation: the sine and cosine (a rotation at `w`) and the
        // constants (zero rows: the 1, a stuck rod's stroke and velocity, a
        // current that cannot flow); the rest is the dynamics.
        let w = b[S][C];
        let only = |i: usize, k: usize| (0..LEAD).all(|j| j == k || b[i][j] == 0.0);
        let harmonic = w != 0.0;
        if harmonic && !(only(S, C) && only(C, S) && b[C][S] == -w) {
            return None;
        }
        let (mut dynamic, mut nd) = ([0; LEAD], 0);
        let (mut excitation, mut ne) = ([0; LEAD], 0);
        if harmonic {
            (excitation[0], excitation[1], ne) = (S, C, 2);
        }
        for i in (0..LEAD).filter(|&i| !(harmonic && (i == S || i == C))) {
            if (0..LEAD).all(|j| b[i][j] == 0.0) {
                (excitation[ne], ne) = (i, ne + 1);
            } else if i == S || i == C || i == ONE {
                return None;
            } else {
                (dynamic[nd], nd) = (i, nd + 1);
            }
        }
        let (dynamic, excitation) = (&dynamic[..nd], &excitation[..ne]);
        let block = |rows: &[usize], columns: &[usize], of: &Block| {
            let mut out: Block = [[0.0; LEAD]; LEAD];
            for (r, &i) in rows.iter().enumerate() {
                for (s, &j) in columns.iter().enumerate() {
                    out[r][s] = of[i][j];
                }
            }
            out
        };
        let a = block(dynamic, dynamic, &b);
        let coupling = block(dynamic, excitation, &b);
        let e = block(excitation, excitation, &b);
        let (mut weights_p, mut weights_k) = ([[0.0; 4]; LEAD_PAIRS], [[0.0; 4]; LEAD_PAIRS]);
        let mut held = [false; LEAD_PAIRS];
        for (lane, &k) in LANES.iter().enumerate() {
            let Some((x, y, scale)) = pairings[k] else {
                continue;
            };
            let mut q: Block = [[0.0; LEAD]; LEAD];
            for (i, row) in q.iter_mut().enumerate() {
                for (j, qij) in row.iter_mut().enumerate() {
                    *qij = 0.5 * scale * (x[i] * y[j] + y[i] * x[j]) * d[i] * d[j];
                }
            }
            // A^T P_dd + P_dd A = Q_dd; 0 for a form without dynamic pairs
            // (the base's power), whose Sylvester equation may be singular
            // (an undamped rod) though 0 solves it.
            let q_dd = block(dynamic, dynamic, &q);
            let p_dd = if q_dd.iter().flatten().all(|&v| v == 0.0) {
                q_dd
            } else {
                sylvester(&a, nd, &a, nd, &q_dd)?
            };
            // A^T P_de + P_de E = Q_de - P_dd B.
            let mut rhs = block(dynamic, excitation, &q);
            for r in 0..nd {
                for s in 0..ne {
                    rhs[r][s] -= (0..nd).map(|t| p_dd[r][t] * coupling[t][s]).sum::<f64>();
                }
            }
            let p_de = sylvester(&a, nd, &e, ne, &rhs)?;
            // E^T P_ee + P_ee E + K = Q_ee - B^T P_de - P_de^T B =: R.
            let mut r_ee = block(excitation, excitation, &q);
            for r in 0..ne {
                for s in 0..ne {
                    r_ee[r][s] -= (0..nd)
                        .map(|t| coupling[t][r] * p_de[t][s] + p_de[t][r] * coupling[t][s])
                        .sum::<f64>();
                }
            }
            // With `S' = w C`, `C' = -w S` and the constants `u`: the
            // S^2 - C^2 and S C parts from `d(S C) = w (C^2 - S^2)` and
            // `d(S^2) = 2 w S C`, the S u and C u parts from `d(C u) = -w S
            // u` and `d(S u) = w C u`; `S^2 + C^2` and `u u` stay in K.
            let (mut p_ee, mut k_ee): (Block, Block) = ([[0.0; LEAD]; LEAD], [[0.0; LEAD]; LEAD]);
            let constants = if harmonic {
                let (ss, sc, cc) = (r_ee[0][0], r_ee[0][1], r_ee[1][1]);
                (k_ee[0][0], k_ee[1][1]) = (0.5 * (ss + cc), 0.5 * (ss + cc));
                p_ee[0][0] = sc / w;
                (p_ee[0][1], p_ee[1][0]) = ((cc - ss) / (4.0 * w), (cc - ss) / (4.0 * w));
                for u in 2..ne {
                    (p_ee[0][u], p_ee[u][0]) = (r_ee[1][u] / w, r_ee[1][u] / w);
                    (p_ee[1][u], p_ee[u][1]) = (-r_ee[0][u] / w, -r_ee[0][u] / w);
                }
                2
            } else {
                0
            };
            for r in constants..ne {
                for s in constants..ne {
                    k_ee[r][s] = r_ee[r][s];
                }
            }
            // The whole P and K, by the leading entries.
            let (mut p, mut kk): (Block, Block) = ([[0.0; LEAD]; LEAD], [[0.0; LEAD]; LEAD]);
            for (r, &i) in dynamic.iter().enumerate() {
                for (s, &j) in dynamic.iter().enumerate() {
                    p[i][j] = p_dd[r][s];
                }
                for (s, &j) in excitation.iter().enumerate() {
                    (p[i][j], p[j][i]) = (p_de[r][s], p_de[r][s]);
                }
            }
            for (r, &i) in excitation.iter().enumerate() {
                for (s, &j) in excitation.iter().enumerate() {
                    (p[i][j], kk[i][j]) = (p_ee[r][s], k_ee[r][s]);
                }
            }
            // At rounding, and not so large that its differences lose the integral.
            let size = |x: &Block| x.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
            let (q_size, p_size) = (size(&q), size(&p));
            let rate = b
                .iter()
                .map(|row| row.iter().map(|v| v.abs()).sum::<f64>())
                .fold(0.0, f64::max);
            let mut residual = 0.0f64;
            for i in 0..LEAD {
                for j in 0..LEAD {
                    let lyapunov: f64 = (0..LEAD).map(|t| b[t][i] * p[t][j] + p[i][t] * b[t][j]).sum();
                    residual = residual.max((lyapunov + kk[i][j] - q[i][j]).abs());
                }
            }
            if !(residual <= 1e-12 * (q_size + rate * p_size) && p_size <= LONGEST_PRIMITIVE * q_size) {
                return None;
            }
            for j in 0..LEAD {
                for i in 0..=j {
                    let (unscale, both) = (1.0 / (d[i] * d[j]), if i == j { 1.0 } else { 2.0 });
                    weights_p[pair(i, j)][lane] = 0.5 * p[i][j] * unscale * both;
                    weights_k[pair(i, j)][lane] = kk[i][j] * unscale * both;
                    held[pair(i, j)] |= kk[i][j] != 0.0;
                }
            }
        }
        let (mut k, mut k_len) = ([(0, 0, [0.0; 4]); LEAD_PAIRS], 0);
        for j in 0..LEAD {
            for i in (0..=j).filter(|&i| held[pair(i, j)]) {
                (k[k_len], k_len) = ((i, j, weights_k[pair(i, j)]), k_len + 1);
            }
        }
        Some(Self { p: weights_p, k, k_len })
    }

    /// A piece's forms (as [`Piece::forms`]) of the leading pairs over `tau`,
    /// given `E = exp(M tau) - 1` (as [`van_loan`] keeps it, apart): the
    /// Gram matrix `phi^T P phi - P + tau K` of each form as `E^T (P + P E)
    /// + P E + tau K`, of terms as small as `E` over a short piece rather
    /// than of the size of `P`.
    // Both triangles of each block are filled by their indices.
    #[allow(clippy::needless_range_loop)]
    fn leading_forms(&self, increment: &Mat, tau: f64, forms: &mut [[f64; 4]; PAIRS]) {
        let mut e: Block = [[0.0; LEAD]; LEAD];
        for (i, row) in e.iter_mut().enumerate() {
            for (j, eij) in row.iter_mut().enumerate() {
                *eij = increment[(i, j)];
            }
        }
        for lane in 0..4 {
            let (mut p, mut k): (Block, Block) = ([[0.0; LEAD]; LEAD], [[0.0; LEAD]; LEAD]);
            for j in 0..LEAD {
                for i in 0..=j {
                    // The weights are halved, off the diagonal both triangles'.
                    let w = self.p[pair(i, j)][lane];
                    let v = if i == j { 2.0 * w } else { w };
                    (p[i][j], p[j][i]) = (v, v);
                }
            }
            for &(i, j, weights) in &self.k[..self.k_len] {
                let v = if i == j { weights[lane] } else { 0.5 * weights[lane] };
                (k[i][j], k[j][i]) = (v, v);
            }
            let mut pe: Block = [[0.0; LEAD]; LEAD];
            for i in 0..LEAD {
                for j in 0..LEAD {
                    pe[i][j] = (0..LEAD).map(|t| p[i][t] * e[t][j]).sum();
                }
            }
            let gram = |i: usize, j: usize| -> f64 {
                let outer: f64 = (0..LEAD).map(|t| e[t][i] * (p[t][j] + pe[t][j])).sum();
                outer + pe[i][j] + tau * k[i][j]
            };
            for j in 0..LEAD {
                for i in 0..=j {
                    forms[pair(i, j)][lane] = if i == j { gram(i, i) } else { gram(i, j) + gram(j, i) };
                }
            }
        }
    }

    /// The integrals (as [`ExtendedHarvester::integrals`]) of the piece
    /// from `x` by `change` over `tau`, of the first `L` lanes.
    fn integrals<const L: usize>(&self, x: &[f64; N], change: &[f64; N], tau: f64) -> [f64; 4] {
        let mut through = [0.0; LEAD];
        for i in 0..LEAD {
            through[i] = x[i] + (x[i] + change[i]);
        }
        // Twice x1_i x1_j - x0_i x0_j for every pair, each place a constant.
        let mut moved = [0.0; LEAD_PAIRS];
        macro_rules! column {
            ($j:literal: $($i:literal)*) => {
                $(moved[pair($i, $j)] = change[$i] * through[$j] + change[$j] * through[$i];)*
            };
        }
        column!(0: 0);
        column!(1: 0 1);
        column!(2: 0 1 2);
        column!(3: 0 1 2 3);
        column!(4: 0 1 2 3 4);
        column!(5: 0 1 2 3 4 5);
        let mut sums = [0.0; L];
        for (p, moved) in self.p.iter().zip(moved) {
            for lane in 0..L {
                sums[lane] += p[lane] * moved;
            }
        }
        for (i, j, k) in &self.k[..self.k_len] {
            let held = x[*i] * x[*j] * tau;
            for lane in 0..L {
                sums[lane] += k[lane] * held;
            }
        }
        let mut integrals = [0.0; 4];
        for (lane, &sum) in sums.iter().enumerate() {
            integrals[LANES[lane]] = sum;
        }
        integrals
    }

    /// [`Primitive::integrals`] of the lanes the energies take.
    fn integrals_for(&self, c: &Coefficients, x: &[f64; N], change: &[f64; N], tau: f64) -> [f64; 4] {
        // Two lanes or four: whole vectors.
        if c.l_coil > 0.0 {
            self.integrals::<4>(x, change, tau)
        } else {
            self.integrals::<2>(x, change, tau)
        }
    }
}

/// `X` with `A^T X + X F = R`, `A` of `na` rows and columns, `F` of `nf`
/// (their blocks' leading entries), as one linear system in `X`'s entries;
/// `None` if singular.
fn sylvester(a: &Block, na: usize, f: &Block, nf: usize, r: &Block) -> Option<Block> {
    // At most 3 x 3 (the rod's two states and the current), and 3 x 3 or 2 x 4 to the excitation.
    const MOST: usize = 9;
    let n = na * nf;
    if n > MOST {
        return None;
    }
    let mut system = SMatrix::<f64, MOST, MOST>::identity();
    let mut rhs = SMatrix::<f64, MOST, 1>::zeros();
    let unknown = |i: usize, j: usize| i + j * na;
    for i in 0..na {
        for j in 0..nf {
            let row = unknown(i, j);
            system[(row, row)] = 0.0;
            rhs[row] = r[i][j];
            for k in 0..na {
                system[(row, unknown(k, j))] += a[k][i];
            }
            for k in 0..nf {
                system[(row, unknown(i, k))] += f[k][j];
            }
        }
    }
    let x = system.lu().solve(&rhs)?;
    let mut out: Block = [[0.0; LEAD]; LEAD];
    for i in 0..na {
        for j in 0..nf {
            out[i][j] = x[unknown(i, j)];
        }
    }
    out.iter().flatten().all(|v| v.is_finite()).then_some(out)
}

fn exp(m: &Mat, h: f64) -> Mat {
    (m * h).exp()
}

/// `exp(M tau)` and, for each form `Q` given, `G = integral_0^tau exp(M s)^T
/// Q exp(M s) ds`, so that `integral xi^T Q xi = xi0^T G xi0`, by Van Loan's
/// block exponential `exp([[-M^T, Q], [0, M]] h0) = [[., G1], [0, exp(M h0)]]`,
/// `G = exp(M h0)^T G1`, taken on a short step `h0` (`|M h0| <= 1/4`, `M`
/// balanced, which saves doublings where the excitation's or a stop's
/// entries are large) and doubled back up. The exponential is its Taylor
/// series to degree 14 (the next term is below 1e-17 of `|Q| h0`),
/// evaluated by Horner's rule on the blocks needed only, `exp(M h0)` once
/// for every form, and each `Q`, of rank two, multiplied as its rows: about
/// 200 000 instructions for a piece of three forms, against 350 000 for an
/// exponential for each form. Of any size: a piece's leading block alone
/// takes one of 6 x 6 (see [`ExtendedHarvester::new_piece`]).
#[allow(clippy::type_complexity)]
fn van_loan<const D: usize>(
    m: &SMatrix<f64, D, D>,
    pairings: &[Option<(SMatrix<f64, 1, D>, SMatrix<f64, 1, D>, f64)>; 4],
    tau: f64,
) -> (SMatrix<f64, D, D>, [SMatrix<f64, D, D>; 4], SMatrix<f64, D, D>) {
    type Square<const D: usize> = SMatrix<f64, D, D>;
    const DEGREE: usize = 14;
    // exp(M t) = D exp(B t) D^-1 for B = D^-1 M D, and a form's Gram
    // D^-1 G_B D^-1, G_B that of `D Q D`, whose rows are the rows times D.
    let d_scale = balance(m);
    let (scale, unscale) = (
        Square::<D>::from_diagonal(&SMatrix::<f64, D, 1>::from_iterator(d_scale)),
        Square::<D>::from_diagonal(&SMatrix::<f64, D, 1>::from_iterator(d_scale.map(|x| 1.0 / x))),
    );
    let m = &(unscale * m * scale);
    let pairings = &pairings.map(|p| p.map(|(x, y, w)| (x * scale, y * scale, w)));
    // The larger of the norms of M (for exp(M h0)) and of M^T (for the form's block).
    let norm = (0..D)
        .map(|i| m.row(i).iter().map(|x| x.abs()).sum::<f64>())
        .chain((0..D).map(|j| m.column(j).iter().map(|x| x.abs()).sum::<f64>()))
        .fold(0.0, f64::max);
    let mut doublings = 0;
    let mut h0 = tau;
    while norm * h0 > 0.25 && doublings < 200 {
        h0 *= 0.5;
        doublings += 1;
    }
    let (p, r) = (-m.transpose() * h0, m * h0);
    // T <- I + C T / k, C = [[p, Q h0], [0, r]], T = [[., b], [0, d]] for each form.
    let (mut b, mut d) = ([Square::<D>::zeros(); 4], Square::<D>::identity());
    // `exp(M h0) - 1`, apart: small over a short piece, where the
    // exponential itself rounds it to its own ulp.
    let mut increment = Square::<D>::zeros();
    for k in (1..=DEGREE).rev() {
        let inv = 1.0 / k as f64;
        for (b, pairing) in b.iter_mut().zip(pairings) {
            if let Some((x, y, scale)) = pairing {
                // Q h0 d = (x^T (y d) + y^T (x d)) scale h0 / 2.
                let w = 0.5 * scale * h0;
                let qd = x.transpose() * (y * d * w) + y.transpose() * (x * d * w);
                *b = (p * *b + qd) * inv;
            }
        }
        let rest = r * d * inv;
        if k == 1 {
            increment = rest;
        }
        d = rest + Square::<D>::identity();
    }
    let mut phi = d;
    let mut grams = [Square::<D>::zeros(); 4];
    for ((gram, b), pairing) in grams.iter_mut().zip(&b).zip(pairings) {
        if pairing.is_some() {
            *gram = phi.transpose() * b;
        }
    }
    for _ in 0..doublings {
        for (gram, pairing) in grams.iter_mut().zip(pairings) {
            if pairing.is_some() {
                *gram += phi.transpose() * *gram * phi;
            }
        }
        // (1 + E)^2 - 1 = 2 E + E^2.
        increment = increment * increment + increment * 2.0;
        phi *= phi;
    }
    (
        scale * phi * unscale,
        grams.map(|g| unscale * g * unscale),
        scale * increment * unscale,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Harvester, Inputs};

    const STICKY: Extensions = Extensions {
        f_c: 300.0,
        f_s: 400.0,
        ..Extensions::OFF
    };
    const VISCOUS: Extensions = Extensions {
        c_v: 50.0,
        ..Extensions::OFF
    };
    const STOPS: Extensions = Extensions {
        stroke_max: 0.05,
        k_stop: 1e6,
        c_stop: 500.0,
        ..Extensions::OFF
    };
    const BRIDGE: Extensions = Extensions {
        load_type: 1,
        ..Extensions::OFF
    };
    const BATTERY: Extensions = Extensions {
        load_type: 2,
        ..Extensions::OFF
    };
    /// An electrical time constant L / R of 20 us at 490 Ohm.
    const COIL: Extensions = Extensions {
        l_coil: 0.01,
        ..Extensions::OFF
    };
    const COIL_BATTERY: Extensions = Extensions {
        l_coil: 0.01,
        load_type: 2,
        ..Extensions::OFF
    };
    const ALL: Extensions = Extensions {
        f_c: 300.0,
        f_s: 400.0,
        c_v: 50.0,
        // The friction keeps the stroke within 1.8 mm.
        stroke_max: 0.0015,
        k_stop: 1e6,
        c_stop: 500.0,
        load_type: 2,
        l_coil: 0.01,
        ..Extensions::OFF
    };

    /// Power flow alone, the paper's efficiencies forward with Extensions::OFF's
    /// back-driving ones (0.9 screw, 0.7 gearhead).
    const POWER: Extensions = Extensions {
        efficiency_model: 1,
        ..Extensions::OFF
    };
    /// Power flow behind the bridge into the battery: no current in a band
    /// about z' = 0, where only the rotating inertia's torque is transmitted
    /// and both torques change sign together with z''.
    const POWER_BATTERY: Extensions = Extensions {
        efficiency_model: 1,
        load_type: 2,
        ..Extensions::OFF
    };
    const POWER_COIL_BATTERY: Extensions = Extensions {
        efficiency_model: 1,
        l_coil: 0.01,
        load_type: 2,
        ..Extensions::OFF
    };
    /// The transmission's losses keep the stroke within 1.2 mm.
    const POWER_ALL: Extensions = Extensions {
        efficiency_model: 1,
        stroke_max: 0.0005,
        ..ALL
    };

    /// Each extension alone, and together, in both efficiency models.
    const EACH: [Extensions; 10] = [
        STICKY,
        VISCOUS,
        STOPS,
        BRIDGE,
        BATTERY,
        COIL,
        COIL_BATTERY,
        ALL,
        POWER,
        POWER_ALL,
    ];

    fn run(ext: Extensions, step: f64, duration: f64) -> ExtendedHarvester {
        let mut h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
        h.advance_to(duration, step);
        h
    }

    #[test]
    fn checks_name_the_variable() {
        let bad = [
            (
                Extensions {
                    f_c: -1.0,
                    ..Extensions::OFF
                },
                "F_c",
            ),
            (
                Extensions {
                    f_c: 2.0,
                    f_s: 1.0,
                    ..Extensions::OFF
                },
                "F_s",
            ),
            (
                Extensions {
                    v_bat: -12.0,
                    ..Extensions::OFF
                },
                "V_bat",
            ),
            (
                Extensions {
                    stroke_max: 0.05,
                    ..Extensions::OFF
                },
                "k_stop",
            ),
            (
                Extensions {
                    c_v: f64::NAN,
                    ..Extensions::OFF
                },
                "c_v",
            ),
            (
                Extensions {
                    eta_g_back: 0.0,
                    ..Extensions::OFF
                },
                "eta_g_back",
            ),
            (
                Extensions {
                    load_type: 3,
                    ..Extensions::OFF
                },
                "load_type",
            ),
            (
                Extensions {
                    efficiency_model: 1,
                    eta_b_back: 1.5,
                    ..Extensions::OFF
                },
                "eta_b_back",
            ),
            (
                Extensions {
                    efficiency_model: 2,
                    ..Extensions::OFF
                },
                "efficiency_model",
            ),
        ];
        for (ext, name) in bad {
            let why = ext.check().expect_err(name);
            assert!(why.starts_with(name), "{why}");
        }
        for ext in std::iter::once(Extensions::OFF).chain(EACH) {
            assert_eq!(ext.check(), Ok(()));
        }
        assert!(Extensions::OFF.is_off() && !ALL.is_off() && !POWER.is_off());
    }

    /// Model Exchange's rates are the derivatives of the exact solution: over
    /// a 10-ns piece with no switch in it, each state's and each energy's
    /// change is its rate at the piece's midpoint (the midpoint rule), at 400
    /// points of a run in every configuration.
    #[test]
    fn the_rates_are_the_derivatives_of_the_exact_solution() {
        const H: f64 = 1e-8;
        for ext in EACH {
            let mut at = run(ext, 1e-3, 0.05);
            let mut checked = 0;
            for _ in 0..400 {
                at.step(3.7e-4);
                let (mut mid, mut end) = (at.clone(), at.clone());
                mid.step(0.5 * H);
                end.step(H);
                if end.switches != at.switches {
                    continue;
                }
                checked += 1;
                let r = mid.rates();
                let (e0, e1) = (at.energies, end.energies);
                let changes = [
                    ("z", at.z, end.z, r.velocity),
                    ("v", at.v, end.v, r.acceleration),
                    ("current", at.current, end.current, r.current),
                    ("E_in", e0.e_in, e1.e_in, r.input),
                    ("E_load", e0.e_load, e1.e_load, r.load),
                    ("E_int", e0.e_int, e1.e_int, r.internal),
                    ("E_friction", e0.e_friction, e1.e_friction, r.friction),
                    ("E_stop", e0.e_stop, e1.e_stop, r.stop),
                    ("E_diode", e0.e_diode, e1.e_diode, r.diode),
                    ("E_bat", e0.e_bat, e1.e_bat, r.bat),
                ];
                for (name, before, after, rate) in changes {
                    let slope = (after - before) / H;
                    // The midpoint rule's error, (lambda H)^2 / 24 of the
                    // rate, is below 1e-10 for the fastest mode here (a
                    // coil's R / L of 5e4 1/s); the rounding of the two
                    // values, a few ulps over H, is the floor.
                    let floor = 8.0 * f64::EPSILON * before.abs().max(after.abs()) / H;
                    assert!(
                        (slope - rate).abs() <= 1e-6 * rate.abs() + floor,
                        "{ext:?}: {name} at t = {}: rate {rate}, slope {slope}",
                        at.time
                    );
                }
            }
            assert!(checked > 300, "{ext:?}: {checked}");
        }
    }

    #[test]
    fn with_everything_off_it_is_the_linear_stepper() {
        // Two exact integrations of one linear system: they differ by rounding.
        let ext = run(Extensions::OFF, 1e-3, 2.0);
        let mut lin = Harvester::new(Params::PAPER, Inputs::PAPER, 0.0);
        lin.advance_to(2.0, 1e-3);
        assert_eq!(ext.switches, 0);
        assert!((ext.z - lin.z).abs() < 1e-12, "{} vs {}", ext.z, lin.z);
        assert!((ext.v - lin.v).abs() < 1e-10, "{} vs {}", ext.v, lin.v);
        let e = ext.energies;
        assert!(
            (e.e_load - lin.e_load).abs() < 1e-10 * lin.e_load,
            "{} vs {}",
            e.e_load,
            lin.e_load
        );
        assert!((e.e_int - lin.e_int).abs() < 1e-10 * lin.e_int);
    }

    /// The energy balance over 20 s at 1 ms, relative to `E_in`.
    fn imbalance(ext: Extensions) -> (f64, ExtendedHarvester) {
        let start = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0).stored_energy();
        let h = run(ext, 1e-3, 20.0);
        ((h.balance(start) - h.energies.e_in).abs() / h.energies.e_in, h)
    }

    #[test]
    fn energy_balances_for_each_extension_and_all_together() {
        // Every energy is an exact integral (Van Loan or a closed form), and a
        // switch is located to 1e-13 s: what is left is rounding, summed over
        // 20 000 steps (a few 1e-12 of E_in).
        for (name, ext) in [
            ("off", Extensions::OFF),
            ("viscous", VISCOUS),
            ("sticky", STICKY),
            ("stops", STOPS),
            ("bridge", BRIDGE),
            ("battery", BATTERY),
            ("coil", COIL),
            ("coil and battery", COIL_BATTERY),
            ("all", ALL),
            ("power", POWER),
            ("power and battery", POWER_BATTERY),
            ("power, coil and battery", POWER_COIL_BATTERY),
            ("power and all", POWER_ALL),
            // Light viscous friction behind the battery: the blocking rod's
            // primitive at a long time scale, whose differences round most.
            ("light viscous and battery", Extensions { c_v: 10.0, ..BATTERY }),
        ] {
            let (error, h) = imbalance(ext);
            assert!(error < 1e-9, "{name}: {error:e} of E_in = {}", h.energies.e_in);
            let e = h.energies;
            // Each extension's own sink takes energy.
            let sink = match name {
                "viscous" | "sticky" | "light viscous and battery" => e.e_friction,
                "stops" => e.e_stop,
                "bridge" => e.e_diode,
                "battery" | "coil and battery" => e.e_bat,
                "all" | "power and all" => e.e_friction.min(e.e_stop).min(e.e_bat),
                // The transmission's losses are friction.
                "power" | "power and battery" | "power, coil and battery" => e.e_friction,
                _ => e.e_load,
            };
            assert!(sink > 0.0, "{name}: {e:?}");
            if name == "light viscous and battery" {
                assert!(h.cache.regimes.iter().all(|d| d.primitive.is_some()), "{name}");
            }
        }
    }

    /// The largest differences of z (relative to its largest value) and of
    /// E_load (relative to its end value) between `ext` and the linear model
    /// over 5 s at 1 ms.
    fn departure(ext: Extensions) -> (f64, f64) {
        let mut a = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
        let mut b = ExtendedHarvester::new(Params::PAPER, Extensions::OFF, Inputs::PAPER.r_load, 0.0);
        let (mut dz, mut z_max) = (0.0f64, 0.0f64);
        for _ in 0..5000 {
            a.step(1e-3);
            b.step(1e-3);
            dz = dz.max((a.z - b.z).abs());
            z_max = z_max.max(b.z.abs());
        }
        let de = (a.energies.e_load - b.energies.e_load).abs() / b.energies.e_load;
        (dz / z_max, de)
    }

    #[test]
    fn small_friction_and_wide_stops_converge_to_the_linear_model() {
        // Friction forces of size F perturb the response by O(F / (m A w^2))
        // (440 N here): ten times less friction, about ten times closer.
        for make in [
            |x: f64| Extensions {
                f_c: x,
                f_s: 1.5 * x,
                ..Extensions::OFF
            },
            |x: f64| Extensions {
                c_v: x,
                ..Extensions::OFF
            },
        ] {
            let (dz1, de1) = departure(make(1.0));
            let (dz2, de2) = departure(make(0.1));
            assert!(dz1 < 0.05 && de1 < 0.05, "{dz1:e} {de1:e}");
            for (big, small) in [(dz1, dz2), (de1, de2)] {
                let ratio = small / big;
                assert!(ratio > 0.05 && ratio < 0.2, "{big:e} -> {small:e}");
            }
        }
        // The coil lags the current by L / (R_int + R_load): at first order in L.
        let coil = |l: f64| Extensions {
            l_coil: l,
            ..Extensions::OFF
        };
        let (dz1, de1) = departure(coil(0.01));
        let (dz2, de2) = departure(coil(0.001));
        assert!(dz1 < 0.01 && de1 < 0.01, "{dz1:e} {de1:e}");
        for (big, small) in [(dz1, dz2), (de1, de2)] {
            let ratio = small / big;
            assert!(ratio > 0.08 && ratio < 0.12, "coil: {big:e} -> {small:e}");
        }
        // Stops beyond the largest stroke (0.23 m at 490 Ohm) are never hit.
        let (dz, de) = departure(Extensions {
            stroke_max: 1.0,
            k_stop: 1e6,
            c_stop: 500.0,
            ..Extensions::OFF
        });
        assert!(dz < 1e-12 && de < 1e-12, "{dz:e} {de:e}");
    }

    #[test]
    fn sticking_is_a_regime() {
        // With 400 N of static friction against the 440 N the sine drives
        // the mass with, the rod stops and sticks for a while (74 ms in 2 s).
        let mut h = ExtendedHarvester::new(Params::PAPER, STICKY, Inputs::PAPER.r_load, 0.0);
        let mut stuck_time = 0.0;
        for _ in 0..2000 {
            h.step(1e-3);
            if h.regime.slide == 0 {
                stuck_time += 1e-3;
                assert_eq!(h.v, 0.0);
            }
        }
        assert!(stuck_time > 0.02 && stuck_time < 1.9, "{stuck_time}");
        assert!(h.switches > 10, "{}", h.switches);
    }

    #[test]
    fn a_guarded_piece_finds_a_graze_within_it() {
        // Stuck, the rod breaks away where the driving force passes F_s. The
        // stuck regime's scan is 0.05 rad of the excitation (1.17 ms), so a
        // 3-ms step about the force's peak is one guarded piece, in which a
        // peak above F_s by less than the 0.9 N the force falls in 1.5 ms
        // holds the break-away exit at neither end: only the guard (the
        // exit's rate falls from > 0 to < 0) sees it, and takes the piece
        // again in scans of 1 ms, which find a graze above F_s by more than
        // the force falls in 0.5 ms (0.1 N). 60 steps of 0.05 ms find it too.
        let at = |z: f64, time: f64| {
            let mut h = ExtendedHarvester::new(Params::PAPER, STICKY, Inputs::PAPER.r_load, time);
            (h.z, h.v) = (z, 0.0);
            h.regime = Regime { slide: 0, ..h.regime };
            h
        };
        // The guard of breaking away upward, stuck at z at `time`.
        let guard = |z: f64, time: f64| at(z, time).exit_guards()[0];
        // The force's peak: the best of a 1-ms scan over a period, refined
        // by ternary search.
        let period = 1.0 / Params::PAPER.frequency;
        let mut peak = (0..(period * 1e3) as usize)
            .map(|k| k as f64 * 1e-3)
            .max_by(|&a, &b| guard(0.0, a).total_cmp(&guard(0.0, b)))
            .unwrap();
        let (mut lo, mut hi) = (peak - 1e-3, peak + 1e-3);
        while hi - lo > 1e-9 {
            let (a, b) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
            if guard(0.0, a) < guard(0.0, b) {
                lo = a;
            } else {
                hi = b;
            }
        }
        peak = 0.5 * (lo + hi);
        // The guard is affine in z: z for a peak `excess` above F_s.
        let (g0, per_z) = (guard(0.0, peak), (guard(1e-4, peak) - guard(0.0, peak)) / 1e-4);
        let start = peak - 1.5e-3;
        let mut grazes = 0;
        for excess in [-0.3, -0.1, 0.2, 0.3, 0.5, 0.7, 0.85] {
            let z = (excess - g0) / per_z;
            let (mut coarse, mut fine) = (at(z, start), at(z, start));
            // Stuck at the piece's ends on the stuck regime's own solution.
            let ends = [guard(z, start), guard(z, start + 3e-3)];
            if excess > 0.0 && ends.iter().all(|&g| g < 0.0) {
                grazes += 1;
            }
            coarse.step(3e-3);
            for _ in 0..60 {
                fine.step(5e-5);
            }
            assert_eq!(coarse.switches, fine.switches, "{excess} N above F_s");
            assert_eq!(coarse.switches > 0, excess > 0.0, "{excess} N above F_s");
            let scale_v = 1e-3 * Params::PAPER.excitation_pulsation();
            assert!(
                (coarse.z - fine.z).abs() < 1e-12,
                "{excess} N: z {} vs {}",
                coarse.z,
                fine.z
            );
            assert!(
                (coarse.v - fine.v).abs() < 1e-9 * scale_v,
                "{excess} N: v {} vs {}",
                coarse.v,
                fine.v
            );
        }
        // The guard, not the ends, found these.
        assert_eq!(grazes, 5);
    }

    #[test]
    fn the_communication_step_does_not_matter() {
        for (name, ext) in [
            ("sticky", STICKY),
            ("stops", STOPS),
            ("battery", BATTERY),
            ("coil and battery", COIL_BATTERY),
            ("all", ALL),
            ("power", POWER),
            ("power and battery", POWER_BATTERY),
            ("power, coil and battery", POWER_COIL_BATTERY),
            ("power and all", POWER_ALL),
        ] {
            // At 0.1 ms no piece spans more than a scan; at the longer steps
            // the pieces on a stop are guarded (three scans, taken again in
            // scans where an exit turns back): a crossing a guard let through
            // would show here, as a 1e-3 of the stroke or more. The 200 000
            // steps at 0.1 ms round to 1e-9 of it (seen: 1.0e-9 on the stops,
            // the same before the guard), hence 1e-8 for that run.
            let runs = [
                (run(ext, 1e-3, 20.0), 1e-9),
                (run(ext, 1e-4, 20.0), 1e-8),
                (run(ext, 1e-2, 20.0), 1e-9),
                (run(ext, 20.0, 20.0), 1e-9),
            ];
            let scale_z = 0.05;
            let scale_v = scale_z * Params::PAPER.excitation_pulsation();
            let scale_e = runs[0].0.energies.e_in;
            for (r, tolerance) in &runs[1..] {
                let (a, b, tolerance) = (&runs[0].0, r, *tolerance);
                assert!((a.z - b.z).abs() < tolerance * scale_z, "{name}: z {} vs {}", a.z, b.z);
                assert!((a.v - b.v).abs() < tolerance * scale_v, "{name}: v {} vs {}", a.v, b.v);
                let (ea, eb) = (a.energies, b.energies);
                for (x, y) in [
                    (ea.e_in, eb.e_in),
                    (ea.e_load, eb.e_load),
                    (ea.e_friction, eb.e_friction),
                    (ea.e_stop, eb.e_stop),
                    (ea.e_bat, eb.e_bat),
                ] {
                    assert!((x - y).abs() < tolerance * scale_e, "{name}: {ea:?} vs {eb:?}");
                }
            }
        }
    }

    #[test]
    fn agrees_with_the_scipy_reference() {
        // python/ehsa_fmu/extended_reference.py: solve_ivp (DOP853, rtol 1e-12)
        // with event functions, restarted at each switch. Its error, a few
        // 1e-10 of each scale over 2 s, and the 1e-13 s switch location leave
        // 1e-7 of the scale (z: 0.05 m, v: 2 m/s, energies: E_in) as margin.
        let table = include_str!("../tests/data/extended_reference.txt");
        let cases = [
            ("sticky", STICKY),
            ("stops", STOPS),
            ("battery", BATTERY),
            (
                "coil_battery",
                Extensions {
                    l_coil: 0.1,
                    load_type: 2,
                    ..Extensions::OFF
                },
            ),
            ("power", POWER),
            ("power_battery", POWER_BATTERY),
            (
                "power_sticky_coil_battery",
                Extensions {
                    l_coil: 0.1,
                    load_type: 2,
                    efficiency_model: 1,
                    ..STICKY
                },
            ),
        ];
        let mut compared = 0;
        for (name, ext) in cases {
            let mut h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
            for line in table.lines().filter(|l| l.split(' ').next() == Some(name)) {
                let x: Vec<f64> = line.split(' ').skip(1).map(|w| w.parse().expect("a number")).collect();
                h.advance_to(x[0], 1e-3);
                let e = h.energies;
                let ours = [
                    h.z,
                    h.v,
                    e.e_in,
                    e.e_load,
                    e.e_int,
                    e.e_friction,
                    e.e_stop,
                    e.e_diode,
                    e.e_bat,
                ];
                let scales = [0.05, 2.0, x[3], x[3], x[3], x[3], x[3], x[3], x[3]];
                for (k, (a, b)) in ours.iter().zip(&x[1..]).enumerate() {
                    assert!(
                        (a - b).abs() < 1e-7 * scales[k],
                        "{name} at {} s, column {k}: {a} vs {b}",
                        x[0]
                    );
                }
                compared += 1;
            }
        }
        assert_eq!(compared, 28);
    }

    #[test]
    fn external_base_motion_keeps_the_balance() {
        // The base driven from the inputs only (A = 0): the acceleration as a
        // quadratic polynomial per step (value, rate and second rate of
        // -20 sin(5 t)), the base velocity following it. The balance holds for
        // the motion the model integrates, whatever the polynomial's error.
        let params = Params {
            amplitude: 0.0,
            ..Params::PAPER
        };
        for ext in [STICKY, STOPS, COIL_BATTERY, ALL, POWER, POWER_ALL] {
            let mut h = ExtendedHarvester::new(params, ext, Inputs::PAPER.r_load, 0.0);
            h.v_base = 4.0; // 4 cos(5 t), whose rate is the acceleration
            let start = h.stored_energy();
            for i in 0..5000 {
                let t = i as f64 * 1e-3;
                let (s, c) = (5.0 * t).sin_cos();
                h.a_base = [-20.0 * s, -100.0 * c, 500.0 * s];
                h.step(1e-3);
            }
            // The body starts with 192 J, which it may give back: E_in may be
            // negative, so that is the scale.
            let e_in = h.energies.e_in;
            let error = (h.balance(start) - e_in).abs();
            assert!(error < 1e-9 * start, "{ext:?}: {error:e} of {start} J");
            // The carried base velocity follows 4 cos(5 t) to the polynomial's error.
            assert!((h.v_base - 4.0 * (25.0f64).cos()).abs() < 1e-6, "{}", h.v_base);
        }
    }

    /// The paper's parameters with the rotating inertia `j` times Table 1's.
    fn with_inertia(j: f64) -> Params {
        let p = Params::PAPER;
        Params {
            j_m: j * p.j_m,
            j_g: j * p.j_g,
            j_b: j * p.j_b,
            ..p
        }
    }

    #[test]
    fn each_power_direction_is_a_linear_regime_of_its_own() {
        // Table 1 at 490 Ohm by hand (d = 0.06 / 2 pi): J_m k_g^2 / d^2 =
        // 18.9496 kg, (J_g + J_b) / d^2 = 1.38789 kg; the mass is
        // m + e_b (e_g 18.9496 + 1.38789) and the damping e_b e_g k_t k_e k_g^2 /
        // (d^2 R), with e = 1 / eta forward and eta_back back-driven.
        let h = ExtendedHarvester::new(Params::PAPER, POWER, Inputs::PAPER.r_load, 0.0);
        let c = h.coefficients();
        for ((gear, screw), m_r, c_r) in [
            ((1, 1), 49.49345032829418, 115.71034427227768),
            ((-1, -1), 37.18737061655956, 57.4796920689753),
            ((-1, 1), 39.4238252825258, 67.22771002219332),
            ((1, -1), 45.796900030691525, 98.93234435279741),
        ] {
            let r = Regime {
                slide: 1,
                stop: 0,
                clipped: false,
                conduct: 1,
                gear,
                screw,
            };
            let m = h.matrix(&c, r);
            // Rounding of a few operations on numbers given to 16 digits.
            let close = |a: f64, b: f64| (a - b).abs() < 1e-12 * b.abs();
            assert!(close(-m[(V, Z)], Params::PAPER.k / m_r), "{r:?}: {}", m[(V, Z)]);
            assert!(close(-m[(V, V)], c_r / m_r), "{r:?}: {}", m[(V, V)]);
        }
    }

    #[test]
    fn power_flow_switches_direction_through_the_cycle() {
        // The rotor's 19 kg at the stroke back-drive the gearhead and screw
        // wherever it decelerates faster than the current brakes it, near
        // each reversal: all four directions of 5 s, many times.
        let mut h = ExtendedHarvester::new(Params::PAPER, POWER, Inputs::PAPER.r_load, 0.0);
        let mut seen = std::collections::BTreeSet::new();
        for _ in 0..5000 {
            h.step(1e-3);
            seen.insert((h.regime.slide, h.regime.gear, h.regime.screw));
        }
        assert!(h.switches > 100, "{}", h.switches);
        for direction in [1, -1] {
            assert!(seen.iter().any(|r| r.0 == direction), "{seen:?}");
            assert!(seen.iter().any(|r| r.1 == direction), "{seen:?}");
            assert!(seen.iter().any(|r| r.2 == direction), "{seen:?}");
        }
        // The mode's power digits: 1 forward, 2 back-driven.
        let r = Regime {
            slide: 1,
            stop: 0,
            clipped: false,
            conduct: 1,
            gear: -1,
            screw: 1,
        };
        assert_eq!(r.code(), 12323);
        assert_eq!(Regime { gear: 0, screw: 0, ..r }.code(), 323);
    }

    #[test]
    fn lossless_power_flow_is_the_lossless_paper_model() {
        // Every efficiency 1: both models are the same linear system, the
        // power-flow one with its (now immaterial) switches on the way.
        let lossless = Params {
            eta_b: 1.0,
            eta_g: 1.0,
            ..Params::PAPER
        };
        let ext = Extensions {
            efficiency_model: 1,
            eta_b_back: 1.0,
            eta_g_back: 1.0,
            ..Extensions::OFF
        };
        for (name, ext, paper) in [
            ("power", ext, Extensions::OFF),
            (
                "power and all",
                Extensions {
                    efficiency_model: 1,
                    ..POWER_ALL
                },
                Extensions {
                    efficiency_model: 0,
                    ..POWER_ALL
                },
            ),
        ] {
            let ext = Extensions {
                eta_b_back: 1.0,
                eta_g_back: 1.0,
                ..ext
            };
            let mut a = ExtendedHarvester::new(lossless, ext, Inputs::PAPER.r_load, 0.0);
            let mut b = ExtendedHarvester::new(lossless, paper, Inputs::PAPER.r_load, 0.0);
            a.advance_to(5.0, 1e-3);
            b.advance_to(5.0, 1e-3);
            assert!(a.switches > b.switches, "{name}");
            // Exact integrations of one system, rounding apart (and the
            // switches' 1e-13 s, where the regimes agree).
            assert!((a.z - b.z).abs() < 1e-10 * 0.05, "{name}: {} vs {}", a.z, b.z);
            assert!((a.v - b.v).abs() < 1e-10 * 2.0, "{name}: {} vs {}", a.v, b.v);
            let (ea, eb) = (a.energies, b.energies);
            for (x, y) in [
                (ea.e_in, eb.e_in),
                (ea.e_load, eb.e_load),
                (ea.e_int, eb.e_int),
                (ea.e_friction, eb.e_friction),
                (ea.e_bat, eb.e_bat),
            ] {
                assert!((x - y).abs() < 1e-10 * eb.e_in, "{name}: {ea:?} vs {eb:?}");
            }
        }
    }

    #[test]
    fn without_rotating_inertia_power_flows_forward_in_closed_form() {
        // J = 0: the motor's torque is k_t I = k_t K z' / R, with z' always:
        // the power flows toward the generator, through the gearhead at
        // 1 / eta_g and the screw at 1 / eta_b, and the rod sees the linear
        // m z'' + c z' + k z = -m y'' with c = k_t k_e k_g^2 / (eta_g eta_b d^2 R).
        // The closed form is the paper's with that damping and m_eq = m:
        // eta_b' = 1, eta_g'^2 = 1 / (eta_g eta_b).
        let p = with_inertia(0.0);
        let r_load = Inputs::PAPER.r_load;
        let equivalent = Params {
            eta_b: 1.0,
            eta_g: 1.0 / (p.eta_g * p.eta_b).sqrt(),
            ..p
        };
        let exact = crate::closed_form::SineResponse::new(&equivalent, r_load);
        let mut h = ExtendedHarvester::new(p, POWER, r_load, 0.0);
        for i in 1..=20 {
            h.advance_to(f64::from(i) * 0.25, 1e-3);
            assert_eq!((h.regime.gear, h.regime.screw), (1, 1));
            let (z, v) = exact.state(h.time);
            // The closed form's own rounding (exponentials of 5 s) and the
            // stepper's: 1e-10 of the scales.
            assert!((h.z - z).abs() < 1e-10 * 0.05, "{} s: {} vs {z}", h.time, h.z);
            assert!((h.v - v).abs() < 1e-10 * 2.0, "{} s: {} vs {v}", h.time, h.v);
        }
        // The transmission loses (1 / (eta_g eta_b) - 1) of what reaches the
        // generator's circuit.
        let e = h.energies;
        let ratio = e.e_friction / (e.e_load + e.e_int);
        let expected = 1.0 / (p.eta_g * p.eta_b) - 1.0;
        assert!((ratio - expected).abs() < 1e-10 * expected, "{ratio} vs {expected}");
    }
    #[test]
    fn a_primitive_integrates_its_forms() {
        // Against Van Loan's moments from the state, over lengths from a
        // microsecond to 20 steps (the regime's equation, switch or not),
        // within `assert_integrals_agree`'s bounds.
        for ext in [STICKY, STOPS, COIL_BATTERY, ALL, POWER_ALL] {
            let mut h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
            let c = h.coefficients();
            let mut pieces = Vec::new();
            for step in 0..3000 {
                h.regime_data(&c, h.regime);
                if let Some(primitive) = h.cache.regime().primitive {
                    let tau = [1e-6, 1e-4, 1e-3, 2e-2][step % 4];
                    let xi = h.xi_with(&c);
                    let (phi, exact) = h.integrals(&c, &h.cache.regime().matrix, h.regime, &xi, tau);
                    let change = phi * xi - xi;
                    let ours = primitive.integrals_for(&c, &xi.data.0[0], &change.data.0[0], tau);
                    let taken = taken_forms(&h, &c);
                    pieces.push((ours, exact, 1e-9, taken));
                    // A cached piece's forms from it too.
                    let slot = h.piece(&c, h.regime, tau, false);
                    assert!(h.cache.piece(slot).leading_only);
                    let (_, cached) = apply(h.cache.piece(slot), &c, &xi);
                    pieces.push((cached, exact, 1e-9, taken));
                }
                h.step(1e-3);
            }
            assert!(pieces.len() > 1000, "{ext:?}: {}", pieces.len());
            assert_integrals_agree(&format!("{ext:?}"), &pieces);
        }
        // A piece made for the leading entries and completed for the
        // external input holds the same bits as one made for both at once,
        // in a fresh instance: a function of its key alone.
        let mut h = ExtendedHarvester::new(Params::PAPER, ALL, Inputs::PAPER.r_load, 0.0);
        let c = h.coefficients();
        h.regime_data(&c, h.regime);
        let slot = h.piece(&c, h.regime, 1e-3, false);
        let leading = *h.cache.piece(slot);
        assert!(leading.leading_only);
        let slot = h.piece(&c, h.regime, 1e-3, true);
        let completed = *h.cache.piece(slot);
        let mut fresh = ExtendedHarvester::new(Params::PAPER, ALL, Inputs::PAPER.r_load, 0.0);
        fresh.regime_data(&c, fresh.regime);
        let slot = fresh.piece(&c, fresh.regime, 1e-3, true);
        let whole = *fresh.cache.piece(slot);
        assert!(!completed.leading_only && !whole.leading_only);
        // The leading piece holds the leading columns of the exponential
        // (from the leading block's own, 6 x 6), the others the whole; both
        // that of the whole matrix but for rounding.
        assert_eq!(leading.phi[..LEAD], whole.phi[..LEAD]);
        assert_eq!(completed.phi, whole.phi);
        let reference = exp(&h.cache.regime().matrix, 1e-3);
        for (j, column) in whole.phi.iter().enumerate() {
            for (i, &entry) in column.iter().enumerate() {
                let scale = 1e-14 * (1.0 + reference[(i, j)].abs());
                assert!(
                    (entry - reference[(i, j)]).abs() < scale,
                    "({i}, {j}): {entry} vs {}",
                    reference[(i, j)]
                );
            }
        }
        assert_eq!(leading.forms[..LEAD_PAIRS], whole.forms[..LEAD_PAIRS]);
        assert_eq!(completed.forms, whole.forms);
        assert!(whole.forms[LEAD_PAIRS..].iter().flatten().any(|&w| w != 0.0));
        // Behind the battery, blocking, the rod is undamped: `integral v^2`
        // grows secularly at the resonance of its own swing and has no
        // primitive; viscous friction damps it and brings one. Without
        // viscous friction no energy takes `v^2` there, and the base's
        // power has one.
        let blocking = Regime {
            slide: 1,
            stop: 0,
            clipped: false,
            conduct: 0,
            gear: 0,
            screw: 0,
        };
        for (c_v, kept) in [(0.0, false), (50.0, true)] {
            let mut h = ExtendedHarvester::new(Params::PAPER, Extensions { c_v, ..BATTERY }, Inputs::PAPER.r_load, 0.0);
            let c = h.coefficients();
            h.regime_data(&c, blocking);
            let d = h.cache.regime();
            let every_form = h.forms(&c, blocking).map(Some);
            let with_v2 = Primitive::new(&d.matrix, &every_form, &d.weights.map(|w| 1.0 / w));
            assert_eq!(with_v2.is_some(), kept, "c_v = {c_v}");
            assert_eq!(d.accrual.takes_v2, kept, "c_v = {c_v}");
            assert!(d.primitive.is_some(), "c_v = {c_v}");
        }
    }

    #[test]
    fn the_rate_without_the_matrix_is_its_product() {
        // At a state with every entry nonzero.
        let xi = vector([1e-3, -0.2, 0.3, -0.95, 1.0, 0.4, 0.05, 2.0, -30.0, 500.0]);
        for_every_regime(|h, c, r| {
            let product = h.matrix(c, r) * xi;
            let mut rate = ExtendedHarvester::rate_but_the_acceleration(c, r, &xi);
            if r.slide != 0 {
                rate[V] = row_dot(&h.acceleration(c, r), &xi);
            }
            for k in 0..N {
                // The same sums as the matrix's; nalgebra's product may
                // order them otherwise: rounding.
                let scale = 1e-15 * (1.0 + product[k].abs());
                assert!(
                    (rate[k] - product[k]).abs() <= scale,
                    "{r:?} entry {k}: {} {}",
                    rate[k],
                    product[k]
                );
            }
        });
    }

    /// A state with every entry nonzero, and the same without the external
    /// input's.
    fn states_with_and_without_the_external_input() -> [[f64; N]; 2] {
        let x = [1e-3, -0.2, 0.3, -0.95, 1.0, 0.4, 0.05, 2.0, -30.0, 500.0];
        let mut leading = x;
        leading[LEAD..].fill(0.0);
        [x, leading]
    }

    #[test]
    fn a_taylor_term_over_the_regimes_layout_is_the_dense_products() {
        let [x, leading] = states_with_and_without_the_external_input();
        for_every_regime(|h, c, r| {
            let m = h.matrix(c, r);
            let layout = Layout::of(&m);
            let current = c.l_coil > 0.0 && r.conduct != 0;
            assert!(
                matches!(layout, Layout::Regime { current: c, .. } if c == current),
                "{r:?}"
            );
            let columns = &m.data.0;
            assert_eq!(
                next_term::<N>(columns, &layout, &x, 0.3),
                next_term::<N>(columns, &Layout::Dense, &x, 0.3),
                "{r:?}"
            );
            assert_eq!(
                next_term::<LEAD>(columns, &layout, &leading, 0.3),
                next_term::<LEAD>(columns, &Layout::Dense, &leading, 0.3),
                "{r:?}"
            );
        });
        // An entry off the layout: dense.
        let mut m = Mat::zeros();
        m[(S, C)] = 1.0;
        m[(Z, S)] = 1.0;
        assert_eq!(Layout::of(&m), Layout::Dense);
    }

    #[test]
    fn an_expansions_state_from_its_change_is_its_state() {
        // at_and_change's state, the start plus the change, against Horner's
        // rule on every term: the same bits, with the external input and
        // without, in every regime, at times within the sub-interval and at
        // its end.
        let [x, leading] = states_with_and_without_the_external_input();
        for_every_regime(|h, c, r| {
            let m = h.matrix(c, r);
            let scales = balance(&m);
            let (norm, weights) = (balanced_norm(&m, &scales), scales.map(|d| 1.0 / d));
            for start in [x, leading] {
                let mut e = Expansion::empty();
                e.expand(&m, &Layout::of(&m), norm, &weights, &vector(start), 1e-3);
                assert!(e.len > 3, "{r:?}: {}", e.len);
                for theta in [1e-6, 0.1, 0.37, 0.999, 1.0] {
                    let (at, change) = e.at_and_change(theta);
                    assert_eq!(at.map(f64::to_bits), e.at(theta).map(f64::to_bits), "{r:?} at {theta}");
                    assert_eq!(change, e.change(theta), "{r:?} at {theta}");
                }
            }
        });
    }

    #[test]
    fn the_power_directions_are_those_of_the_largest_margin_ahead() {
        // resolve_power's margins from dot products against the torque rows
        // themselves and the matrix's rate, at states spread over a cycle,
        // sliding either way, on a stop or not, conducting or not.
        let h = ExtendedHarvester::new(
            Params::PAPER,
            Extensions {
                efficiency_model: 1,
                ..ALL
            },
            Inputs::PAPER.r_load,
            0.0,
        );
        let c = h.coefficients();
        let mut checked = 0;
        for k in 0..200 {
            let phase = f64::from(k) * 0.0314;
            let xi = vector([
                1e-3 * phase.sin(),
                0.2 * (1.7 * phase).cos(),
                phase.sin(),
                phase.cos(),
                1.0,
                0.3 * (2.3 * phase).sin(),
                0.0,
                0.0,
                0.0,
                0.0,
            ]);
            for r in regimes_but_the_screw().filter(|r| r.slide != 0 && r.gear == 1) {
                let (slide, regime) = (r.slide, Regime { screw: 1, ..r });
                let margin = |r: Regime| {
                    let (motor, screw) = h.torques(&c, r);
                    let rate = h.matrix(&c, r) * xi;
                    let ahead =
                        |row: Row, d: i8| f64::from(slide) * f64::from(d) * ((row * xi)[0] + AHEAD * (row * rate)[0]);
                    ahead(motor, r.gear).min(ahead(screw, r.screw))
                };
                let chosen = h.resolve_power(&c, regime, &xi);
                let best = [(1, 1), (-1, -1), (-1, 1), (1, -1)]
                    .map(|(gear, screw)| Regime { gear, screw, ..regime })
                    .into_iter()
                    .max_by(|a, b| margin(*a).total_cmp(&margin(*b)))
                    .unwrap();
                // Apart from near-ties, which rounding may decide either way.
                let (m_chosen, m_best) = (margin(chosen), margin(best));
                assert!(
                    m_chosen >= m_best - 1e-9 * m_best.abs().max(1.0),
                    "{regime:?} at {phase}: {chosen:?} {m_chosen} against {best:?} {m_best}"
                );
                checked += usize::from(chosen != regime);
            }
        }
        // The directions do change over the states.
        assert!(checked > 100, "{checked}");
    }

    /// Every combination of a regime's fields, the screw's direction
    /// against the gearhead's.
    fn regimes_but_the_screw() -> impl Iterator<Item = Regime> {
        let signs = [-1i8, 0, 1];
        signs.into_iter().flat_map(move |slide| {
            signs.into_iter().flat_map(move |stop| {
                [false, true].into_iter().flat_map(move |clipped| {
                    signs.into_iter().flat_map(move |conduct| {
                        signs.into_iter().map(move |gear| Regime {
                            slide,
                            stop,
                            clipped,
                            conduct,
                            gear,
                            screw: -gear,
                        })
                    })
                })
            })
        })
    }

    /// `check` on every regime (as [`regimes_but_the_screw`]) of every
    /// extension at once, without the coil, and with the power flow.
    fn for_every_regime(mut check: impl FnMut(&ExtendedHarvester, &Coefficients, Regime)) {
        let power = Extensions {
            efficiency_model: 1,
            ..ALL
        };
        for ext in [ALL, Extensions { l_coil: 0.0, ..ALL }, power] {
            let h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
            let c = h.coefficients();
            for r in regimes_but_the_screw() {
                check(&h, &c, r);
            }
        }
    }

    #[test]
    fn a_regimes_last_piece_is_found_again_only_while_its_slot_holds_it() {
        // Steps of 1 ms, each regime's 1-ms piece found from its hint, between
        // steps of other lengths, over which the cache (64 slots) turns over
        // and gives the slots of hinted pieces to others. A run whose
        // cache is emptied before every step builds every piece afresh from
        // its key: any piece found in a slot that no longer holds it would
        // show in the bits.
        let mut kept = ExtendedHarvester::new(Params::PAPER, ALL, Inputs::PAPER.r_load, 0.0);
        let mut afresh = ExtendedHarvester::new(Params::PAPER, ALL, Inputs::PAPER.r_load, 0.0);
        // Blocks of 20 steps of 1 ms and 70 of lengths not taken before.
        let lengths = (0..2700).map(|k| {
            if k % 90 < 20 {
                1e-3
            } else {
                1e-4 * (1.0 + f64::from(k) / 2700.0)
            }
        });
        let mut hinted = 0;
        for h in lengths {
            let hint = kept.cache.regimes.get(kept.cache.current).map(|d| d.last_piece);
            hinted += usize::from(hint.is_some_and(|(length, _)| length == h.to_bits()));
            kept.step(h);
            afresh.cache = PieceCache::default();
            afresh.step(h);
            let bits = |x: &ExtendedHarvester| {
                let e = &x.energies;
                [x.z, x.v, x.current, e.e_in, e.e_friction, e.e_stop, e.e_bat].map(f64::to_bits)
            };
            assert_eq!(bits(&kept), bits(&afresh), "after a step of {h} s at {} s", kept.time);
            assert_eq!(kept.regime, afresh.regime);
        }
        assert!(kept.switches > 50, "{} switches", kept.switches);
        assert!(kept.cache.keys.len() == CACHE_CAPACITY, "the cache did not turn over");
        assert!(hinted > 100, "{hinted} steps started on a hinted piece");
    }

    /// A piece's integrals.
    fn integrals_of(outcome: &Outcome) -> [f64; 4] {
        match outcome {
            Outcome::Through { integrals, .. } | Outcome::Exit { integrals, .. } => *integrals,
        }
    }

    /// A piece's integrals, ours and the reference's, the relative bound and
    /// which integrals its regime's energies take.
    type Checked = ([f64; 4], [f64; 4], f64, [bool; 4]);

    /// Which integrals the energies take in `h`'s regime.
    fn taken_forms(h: &ExtendedHarvester, c: &Coefficients) -> [bool; 4] {
        h.wanted_forms(c, h.regime).map(|form| form.is_some())
    }

    /// Each piece's integrals `(ours, reference, relative, taken)`, those its
    /// regime's energies take ([`ExtendedHarvester::wanted_forms`]), within `relative`
    /// of the reference's, or 1e-9 of the integral's mean over the pieces:
    /// a primitive's integrals are differences of forms across the regime's
    /// whole motion (its steady swing, a static offset), and round relative
    /// to that and not to the piece's own (seen: 6e-11 of the mean; 5e-8 of
    /// a piece at a reversal, whose `v^2` is 1e-5 of the mean). 1e-9 of the
    /// mean on each of a run's switches (a tenth of its steps) stays below
    /// 1e-10 of the run's energies, within the balance's 1e-9.
    fn assert_integrals_agree(label: &str, pieces: &[Checked]) {
        for k in 0..4 {
            // Each integral where the piece's regime takes it.
            let taken: Vec<_> = pieces.iter().filter(|p| p.3[k]).collect();
            let mean = taken.iter().map(|p| p.1[k].abs()).sum::<f64>() / taken.len().max(1) as f64;
            for (a, b, relative, _) in taken {
                let error = (a[k] - b[k]).abs();
                assert!(
                    error <= relative * b[k].abs() + 1e-9 * mean,
                    "{label}: integral {k}: {a:?} vs {b:?} (mean {mean:e})"
                );
            }
        }
    }

    #[test]
    fn taylor_pieces_agree_with_the_exponentials() {
        // A piece from the state at each step's start, a step long (or a scan),
        // two ways: the expansion (to 1e-17 of the state) and the exponentials
        // (Van Loan, Newton on exp(M t)). Both exact: without a switch they
        // differ by rounding (seen: 3e-15 of the state, 1.3e-11 of an
        // integral, whose terms may cancel); at a switch by the 1e-13 s of
        // its location times the rates (seen: 1e-11 of the state, 4e-9 of
        // an integral). The integrals twice: from the expansion's series
        // (checked as said) and from the regime's primitive where it has one
        // (see `assert_integrals_agree`).
        let scale = |x: &Vec10| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for ext in [
            STICKY,
            STOPS,
            BATTERY,
            COIL_BATTERY,
            ALL,
            POWER,
            POWER_BATTERY,
            POWER_ALL,
        ] {
            let mut h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
            let (mut through, mut exits, mut closed) = (0, 0, 0);
            let mut pieces = Vec::new();
            for _ in 0..2000 {
                let c = h.coefficients();
                let xi = h.xi_with(&c);
                h.regime_data(&c, h.regime);
                let length = h.cache.regime().scan.min(1e-3);
                let series = {
                    let mut d = *h.cache.regime();
                    d.primitive = None;
                    march(&d, &c, &xi, length, None, &mut Expansion::empty()).expect("not stiff")
                };
                let (d, e) = h.cache.march_parts();
                let with_primitive = march(d, &c, &xi, length, None, e).expect("not stiff");
                let exact = h.exponential_piece(&c, &xi, length, None);
                // The integrals the energies take (v^2 where an energy takes
                // it, I^2 with a coil, v I with power flow too): the
                // stepper's own choice; the series leaves the others.
                let taken = taken_forms(&h, &c);
                if h.cache.regime().primitive.is_some() {
                    let relative = if matches!(exact, Outcome::Exit { .. }) {
                        1e-7
                    } else {
                        1e-9
                    };
                    pieces.push((integrals_of(&with_primitive), integrals_of(&exact), relative, taken));
                    closed += 1;
                }
                let s = scale(&xi);
                let differ = |a: &[f64; 4], b: &[f64; 4]| {
                    (0..4)
                        .filter(|&k| taken[k])
                        .map(|k| (a[k] - b[k]).abs() / b[k].abs().max(1e-300))
                        .fold(0.0, f64::max)
                };
                match (series, exact) {
                    (Outcome::Through { end: a, integrals: ia }, Outcome::Through { end: b, integrals: ib }) => {
                        assert!((a - b).amax() < 1e-13 * s, "{ext:?}: {a} vs {b}");
                        assert!(differ(&ia, &ib) < 1e-9, "{ext:?}: {ia:?} vs {ib:?}");
                        through += 1;
                    }
                    (
                        Outcome::Exit {
                            exit: ea,
                            tau: ta,
                            at: a,
                            integrals: ia,
                        },
                        Outcome::Exit {
                            exit: eb,
                            tau: tb,
                            at: b,
                            integrals: ib,
                        },
                    ) => {
                        // Behind the battery both torques may turn at once
                        // (with z''): either exit leads to the same switch.
                        let power = |e: Exit| matches!(e, Exit::Gear | Exit::Screw);
                        let same = format!("{ea:?}") == format!("{eb:?}") || (power(ea) && power(eb));
                        assert!(same, "{ext:?}: {ea:?} vs {eb:?}");
                        assert!((ta - tb).abs() <= 2e-13, "{ext:?}: {ta} vs {tb}");
                        assert!((a - b).amax() < 1e-9 * s, "{ext:?}: {a} vs {b}");
                        assert!(differ(&ia, &ib) < 1e-7, "{ext:?}: {ia:?} vs {ib:?}");
                        exits += 1;
                    }
                    _ => panic!("{ext:?}: one crossed, the other not"),
                }
                h.step(1e-3);
            }
            assert_integrals_agree(&format!("{ext:?}"), &pieces);
            // The primitive takes most pieces, behind the battery too (whose
            // blocking bridge leaves the rod undamped, its energies without
            // `v^2`).
            assert!(closed > 1000, "{ext:?}: {closed}");
            assert!(through > 1000 && exits > 10, "{ext:?}: {through} {exits}");
        }
        // The coil into the resistor through the bridge (R / L = 5e4 / s) is
        // too stiff for a few expansions: those pieces take the ladder of
        // cached exponentials down to an expansion, checked here against
        // the exponentials alone (Van Loan from the state, Newton on
        // exp(M t)) as above.
        let ext = Extensions {
            l_coil: 0.01,
            load_type: 1,
            ..Extensions::OFF
        };
        let mut h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
        let (mut stiff, mut exits) = (0, 0);
        let mut pieces = Vec::new();
        for _ in 0..500 {
            let c = h.coefficients();
            let xi = h.xi_with(&c);
            h.regime_data(&c, h.regime);
            let length = h.cache.regime().scan.min(1e-3);
            let (d, e) = h.cache.march_parts();
            if march(d, &c, &xi, length, None, e).is_none() {
                stiff += 1;
                let s = scale(&xi);
                let ladder = h.ladder(&c, &xi, length).expect("finite");
                let exact = h.exponential_piece(&c, &xi, length, None);
                // Its march's rest on the conducting regime's primitive.
                let relative = if matches!(exact, Outcome::Exit { .. }) {
                    1e-7
                } else {
                    1e-9
                };
                pieces.push((
                    integrals_of(&ladder),
                    integrals_of(&exact),
                    relative,
                    taken_forms(&h, &c),
                ));
                match (ladder, exact) {
                    (Outcome::Through { end: a, .. }, Outcome::Through { end: b, .. }) => {
                        assert!((a - b).amax() < 1e-13 * s, "{a} vs {b}");
                    }
                    (
                        Outcome::Exit {
                            exit: ea,
                            tau: ta,
                            at: a,
                            ..
                        },
                        Outcome::Exit {
                            exit: eb,
                            tau: tb,
                            at: b,
                            ..
                        },
                    ) => {
                        assert_eq!(format!("{ea:?}"), format!("{eb:?}"));
                        assert!((ta - tb).abs() <= 2e-13, "{ta} vs {tb}");
                        assert!((a - b).amax() < 1e-9 * s, "{a} vs {b}");
                        exits += 1;
                    }
                    _ => panic!("one crossed, the other not"),
                }
            }
            h.step(1e-3);
        }
        assert_integrals_agree("coil, bridge", &pieces);
        assert!(
            stiff > 100 && exits >= 5 && h.switches > 10,
            "{stiff} {exits} {}",
            h.switches
        );
    }
}
