//! The Pareto front of (cost, error) pairs and the cost of reaching an error: pure functions.

/// Indices of the Pareto-optimal points of `(cost, error)` pairs, by increasing cost: a point
/// is on the front when no other point is at most as costly and at most as wrong while better
/// in one of the two. Points with a non-finite cost or error are never on it. Of exact
/// duplicates the first is kept.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len())
        .filter(|&k| points[k].0.is_finite() && points[k].1.is_finite())
        .collect();
    order.sort_by(|&a, &b| {
        let (pa, pb) = (points[a], points[b]);
        pa.0.total_cmp(&pb.0)
            .then(pa.1.total_cmp(&pb.1))
            .then(a.cmp(&b))
    });
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for k in order {
        if points[k].1 < best {
            best = points[k].1;
            front.push(k);
        }
    }
    front
}

/// The index of the cheapest point whose error is at most `target`, if any reaches it.
pub fn cost_to_reach(points: &[(f64, f64)], target: f64) -> Option<usize> {
    (0..points.len())
        .filter(|&k| points[k].0.is_finite() && points[k].1 <= target)
        .min_by(|&a, &b| points[a].0.total_cmp(&points[b].0))
}

/// Up to `count` round target errors `m * 10^k` (m in 1, 3) spread over the finite, positive
/// errors: from just below the largest to the smallest reached, largest first.
pub fn target_errors(errors: &[f64], count: usize) -> Vec<f64> {
    let finite = errors.iter().filter(|e| e.is_finite() && **e > 0.0);
    let (lo, hi) = finite.fold((f64::INFINITY, 0.0f64), |(l, h), &e| (l.min(e), h.max(e)));
    // No finite positive error leaves lo = inf > hi = 0 (neither can be NaN).
    if lo > hi || count == 0 {
        return Vec::new();
    }
    // The round values 1, 3, 10, 30, ... times a power of ten inside [lo, hi].
    let mut round = Vec::new();
    let mut k = hi.log10().floor() as i32;
    loop {
        for m in [3.0, 1.0] {
            // m / 10^-k is the correctly rounded m 10^k (3 * 0.1 is not 0.3).
            let v = if k < 0 {
                m / 10f64.powi(-k)
            } else {
                m * 10f64.powi(k)
            };
            if v <= hi && v >= lo {
                round.push(v);
            }
        }
        if 10f64.powi(k) < lo {
            break;
        }
        k -= 1;
    }
    if round.len() <= count {
        return round;
    }
    // Evenly spaced picks, keeping the first and the last.
    (0..count)
        .map(|i| round[i * (round.len() - 1) / (count - 1).max(1)])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn front_keeps_only_undominated_points_by_increasing_cost() {
        let p = [
            (1.0, 0.5),      // 0: cheapest
            (2.0, 0.6),      // 1: dominated by 0
            (3.0, 0.1),      // 2: front
            (3.0, 0.2),      // 3: same cost, worse than 2
            (0.5, f64::NAN), // 4: failed run
            (10.0, 0.1),     // 5: as good as 2 but dearer
            (20.0, 0.01),    // 6: front
            (2.5, 0.5),      // 7: as wrong as 0, dearer
        ];
        assert_eq!(pareto_front(&p), vec![0, 2, 6]);
        assert_eq!(pareto_front(&[]), Vec::<usize>::new());
        assert_eq!(pareto_front(&[(1.0, 1.0), (1.0, 1.0)]), vec![0]);
        // The front's errors fall strictly while its costs rise.
        let f = pareto_front(&p);
        assert!(
            f.windows(2)
                .all(|w| p[w[0]].0 <= p[w[1]].0 && p[w[0]].1 > p[w[1]].1)
        );
    }

    #[test]
    fn cost_to_reach_is_the_cheapest_point_at_or_below_the_target() {
        let p = [
            (5.0, 0.1),
            (1.0, 0.3),
            (2.0, 0.05),
            (0.1, f64::NAN),
            (9.0, 0.001),
        ];
        assert_eq!(cost_to_reach(&p, 0.3), Some(1));
        assert_eq!(cost_to_reach(&p, 0.1), Some(2), "the cheaper of 0 and 2");
        assert_eq!(cost_to_reach(&p, 0.05), Some(2), "the target itself counts");
        assert_eq!(cost_to_reach(&p, 0.01), Some(4));
        assert_eq!(cost_to_reach(&p, 1e-4), None);
        // It is always a point of the front.
        for t in [0.3, 0.1, 0.01] {
            assert!(pareto_front(&p).contains(&cost_to_reach(&p, t).unwrap()));
        }
    }

    #[test]
    fn targets_are_round_and_inside_the_reached_range() {
        assert_eq!(
            target_errors(&[0.5, 2e-3, f64::NAN], 10),
            vec![0.3, 0.1, 0.03, 0.01, 3e-3]
        );
        let t = target_errors(&[0.5, 2e-3], 3);
        assert_eq!(t, vec![0.3, 0.03, 3e-3]);
        assert!(target_errors(&[f64::NAN], 3).is_empty());
        assert_eq!(
            target_errors(&[0.02], 3),
            Vec::<f64>::new(),
            "no round value in [0.02, 0.02]"
        );
        assert_eq!(target_errors(&[0.01, 0.05], 3), vec![0.03, 0.01]);
    }
}
