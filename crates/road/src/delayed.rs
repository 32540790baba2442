//! Roads under a vehicle's wheels: a delayed road (the rear wheel on the front wheel's
//! track), and the wheel inputs of a half car (one track) and a full car (two tracks).

use mrdamp_core::{Error, Excitation, Result, Road, WheelRoad, ensure_non_negative, ensure_positive};

/// A road seen `delay` seconds later: `x(t − delay)`. Before the wheel reaches the start of
/// the road (`t < delay`) it stands still on the road's first value, `x(0)`, with zero
/// velocity and acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct Delayed<R> {
    road: R,
    delay: f64,
}

impl<R: Road> Delayed<R> {
    /// `road` delayed by `delay` (s), ≥ 0.
    ///
    /// # Errors
    /// When `delay` is negative or not finite.
    pub fn new(road: R, delay: f64) -> Result<Self> {
        ensure_non_negative("delay", delay, "s")?;
        Ok(Self { road, delay })
    }
    /// The delay (s).
    pub fn delay(&self) -> f64 {
        self.delay
    }
}

impl<R: Road> Road for Delayed<R> {
    #[inline(always)]
    fn excitation(&self, t: f64) -> Excitation {
        if t >= self.delay {
            self.road.excitation(t - self.delay)
        } else {
            Excitation { displacement: self.road.excitation(0.0).displacement, ..Excitation::default() }
        }
    }
    fn name(&self) -> &str {
        self.road.name()
    }
}

/// The wheelbase delay `wheelbase / speed` (s) between front and rear wheels.
///
/// # Errors
/// When either is not finite and > 0 (m, m/s).
pub fn wheelbase_delay(wheelbase: f64, speed: f64) -> Result<f64> {
    ensure_positive("wheelbase", wheelbase, "m")?;
    crate::ensure_speed("speed", speed)?;
    Ok(wheelbase / speed)
}

/// One track under a half car: the front wheel on `road`, the rear on the same road delayed
/// by the wheelbase delay.
#[derive(Clone, Debug, PartialEq)]
pub struct SingleTrack<R> {
    front: R,
    rear: Delayed<R>,
}

impl<R: Road + Clone> SingleTrack<R> {
    /// The track `road` with the rear wheel `delay` (s) behind the front one.
    ///
    /// # Errors
    /// When `delay` is invalid.
    pub fn new(road: R, delay: f64) -> Result<Self> {
        Ok(Self { rear: Delayed::new(road.clone(), delay)?, front: road })
    }
}

impl<R: Road> WheelRoad<2> for SingleTrack<R> {
    #[inline(always)]
    fn excitations(&self, t: f64) -> [Excitation; 2] {
        [self.front.excitation(t), self.rear.excitation(t)]
    }
    fn name(&self) -> &str {
        self.front.name()
    }
}

/// Two tracks under a full car, in its corner order (front left, front right, rear left,
/// rear right): the left wheels on `left`, the right wheels on `right`, the rear ones
/// delayed by the wheelbase delay.
#[derive(Clone, Debug, PartialEq)]
pub struct TwoTracks<L, R> {
    left: SingleTrack<L>,
    right: SingleTrack<R>,
}

impl<L: Road + Clone, R: Road + Clone> TwoTracks<L, R> {
    /// The tracks `left` and `right` with the rear wheels `delay` (s) behind the front ones.
    ///
    /// # Errors
    /// When `delay` is invalid.
    pub fn new(left: L, right: R, delay: f64) -> Result<Self, Error> {
        Ok(Self { left: SingleTrack::new(left, delay)?, right: SingleTrack::new(right, delay)? })
    }
}

impl<L: Road, R: Road> WheelRoad<4> for TwoTracks<L, R> {
    #[inline(always)]
    fn excitations(&self, t: f64) -> [Excitation; 4] {
        let [fl, rl] = self.left.excitations(t);
        let [fr, rr] = self.right.excitations(t);
        [fl, fr, rl, rr]
    }
    fn name(&self) -> &str {
        self.left.name()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::Bump;

    #[test]
    fn the_rear_wheel_sees_the_front_input_one_wheelbase_later() {
        let bump = Bump::thesis(2.0).unwrap();
        let delay = wheelbase_delay(2.8, 2.0).unwrap();
        assert!((delay - 1.4).abs() < 1e-15);
        let track = SingleTrack::new(bump, delay).unwrap();
        for t in [0.0, 0.6, 0.7, 1.9, 2.05, 3.0] {
            let [f, r] = track.excitations(t);
            assert_eq!(f, bump.excitation(t));
            let expected = if t >= delay { bump.excitation(t - delay) } else { Excitation::default() };
            assert_eq!(r, expected, "t = {t}");
        }
        let cars = TwoTracks::new(bump, Delayed::new(bump, 0.1).unwrap(), delay).unwrap();
        let [fl, fr, rl, rr] = cars.excitations(2.05);
        assert_eq!((fl, rl), (bump.excitation(2.05), bump.excitation(2.05 - delay)));
        assert_eq!((fr, rr), (bump.excitation(2.05 - 0.1), bump.excitation((2.05 - delay) - 0.1)));
        assert!(Delayed::new(bump, -1.0).is_err() && wheelbase_delay(2.8, 0.0).is_err());
    }
}
