//! `cargo xtask validate heart`: Peskin's left heart beating in a periodic box, loaded by
//! venous reservoirs and an aortic Windkessel.
//!
//! Full: three beats on the 64^3 grid of `cases/heart_left_sinus.ron`, the best build probed
//! so far (aortic cusps built open in sinuses of Valsalva; see the probes below). Measured on the ventricle's cavity volume,
//! the gauges and the valve meters (see `ib_run::heart`):
//!
//! - `ejection_fraction` of the last beat, `(EDV - ESV) / EDV`, in the physiological
//!   [0.45, 0.70];
//! - `aortic_regurgitant_fraction`, `mitral_regurgitant_fraction`: backward over forward
//!   volume through each valve, the largest over the beats after the first, < 0.10 (the
//!   valves really close);
//! - `volume_bookkeeping_error`: the largest gap over the run between the cavity's volume
//!   change and the volume through the valves, relative to the last beat's stroke volume,
//!   < 2%;
//! - `pv_loop_closure`: how far the last beat's pressure–volume loop is from closing
//!   (relative to its volume and pressure ranges), < 5%; `stroke_work`, its area, > 0.
//!
//! Quick (CI, in `--all --quick`): `cases/heart_left.ron` (valves built closed) at 48^3 (h = 0.333 cm, spacing 0.167 cm) over the first
//! 0.2 s: the atrial kick and the start of the ventricular contraction. It checks that the run
//! is stable, that the valves move the right way (the kick carries blood forward through the
//! mitral ring, the closed aortic valve holds the aortic pressure) and the volume bookkeeping.
//! The ejection is not in it: the full form measures it, and does not pass yet (below).
//!
//! Pictures: streaklines on the plane through both valve axes (markers released in bursts
//! across the mitral ring, with the tails of their last 32 ms, and the heart's points near
//! the plane), during filling and during ejection; the P–V loop, volumes, flows and pressures.
//!
//! # Status: the full form does not pass yet
//!
//! Probes on the case's 64^3 grid over the first 0.36 s (`ib run` on `cases/heart_left.ron`
//! with `end_time: 0.36`; diagnostics read from `diagnostics.csv`):
//!
//! - With only the papillary tips tethered in space the heart drifted 6.8 cm down in 0.6 s:
//!   those tethers were the only external force, and a tether fixed in space feeds the mean
//!   flow (the momentum balance is now in the diagnostics). The vessel caps are anchored and
//!   the tips carried by the wall; the epicardium's soft support took the ventricle's swing on
//!   its vessels under the atrial jet from 1.46 to 0.76 cm (largest centroid displacement).
//! - The atrial kick fills the ventricle by 6.1 mL through the mitral ring (peak 140 mL/s).
//! - The mitral valve nearly closes but leaks: in the contraction 15–44 mL/s flow back at a
//!   ventricular pressure of 40–57 mmHg (104 mL/s at 38 mmHg before the chordae were made
//!   slack and the posterior leaflet longer), so the ventricle reaches only 57 mmHg at
//!   0.36 s, just below the aorta's 61 mmHg: the aortic valve has barely begun to open. The
//!   anterior leaflet billows above the ring and the posterior one does not reach it.
//! - Volume bookkeeping: the cavity and the ring meters agree to 0.48 mL (0.4% of the cavity).
//!
//! Probes to 0.45 s (`ib run` on the case with `heart.params` overrides; `kick` the
//! forward mitral volume by 0.16 s, `aortic fwd` the aortic volume from 0.2 s on,
//! `mitral back` the mitral volume from 0.16 s on; branch `mitral` holds the closed mitral
//! leaflets, whose `coaptation_gap` is in spacings, h/2):
//!
//! | grid, kernel | mitral, gap | aortic gap | muscle (stiffness factor, shortening) | kick | aortic 0–0.2 s | peak LV (aorta) | aortic fwd | mitral back |
//! |---|---|---|---|---|---|---|---|---|
//! | 64^3, IB4 | funnel | 1 | 2, 0.3 (defaults) | 6.4 mL | −1.4 mL | 57 (61) mmHg | 0.3 mL | −6.9 mL |
//! | 48^3, IB4 | funnel | 4 | 5, 0.4 | 4.0 | −3.3 | 161 (67) | 2.8 | −24.7 |
//! | 48^3, IB4 | closed, 3 | 1 | 5, 0.4 | 0.7 | −0.7 | 174 (65) | 0.7 | −5.3 |
//! | 48^3, IB4 | closed, 4 | 4 | 5, 0.4 | 1.6 | −3.3 | 174 (65) | 3.5 | −10.6 |
//! | 64^3, IB4 | closed, 4 | 4 | 5, 0.4 | 2.8 | −7.6 | 168 (67) | 9.8 (to 0.42 s) | −22.7 |
//! | 48^3, IB3 | closed, 4 | 4 | 5, 0.4 | 2.4 | −7.4 | 152 (65) | 9.5 | −40.8 |
//! | 48^3, IB3 | closed, 2 | 2 | 5, 0.4 | 0.8 | −3.2 | 164 (65) | 5.3 (to 0.34 s) | −8.7 |
//!
//! What this says:
//! - The default muscle cannot eject: its isovolumic peak, 57 mmHg, is below the aortic
//!   pressure. Stiffening it 5x at full activation with 40% shortening gives 152–177 mmHg.
//! - No valve built here both opens and seals at these grids. Leaflets built closed with their
//!   free edges h/2 apart stay glued shut: 174 mmHg in the ventricle pushes under 1 mL
//!   through the aortic valve, and the closed mitral valve lets under 1 mL through in the
//!   atrial kick. Points much closer than the kernel's support (4h wide for IB4) move with
//!   nearly the same interpolated velocity, so a slit that narrow carries almost no flow. Wider gaps (2h), or the narrower
//!   IB3 kernel, let the valves open a little, but then they leak when closed (−3 to −7 mL
//!   through the aortic valve in 0.2 s of diastole). The open funnel opens well but does not
//!   close.
//! - The aortic ring has a radius of 4h at 64^3, 3h at 48^3. The resolved models this one
//!   follows (Griffith 2012) put several times more cells across the valve.
//!
//! ## Cusps built open (probes of 2026-12-20)
//!
//! `aortic_valve.open_radius` builds the cusps open instead (standing in the aorta on three
//! commissure posts around a central orifice, with a pocket behind each; see the builder's
//! `aortic` module). Probes with the case's overrides `aortic_valve: (open_radius: R,
//! cusp_height: 1.5)` and `ventricle.muscle` at stiffness factor 5 and shortening 0.4, IB4,
//! `ib run` to `end_time` 0.36–0.45 (same columns as above; `aortic 0–0.2 s` includes the
//! valve's closing: it starts open against the Windkessel's 80 mmHg):
//!
//! | grid | mitral | aortic | kick | aortic 0–0.2 s | leak once shut | peak LV (aorta) | aortic fwd | mitral back |
//! |---|---|---|---|---|---|---|---|---|
//! | 64^3 | funnel | open 0.6 | 5.1 mL | −3.2 (−2.5 in the first 30 ms) | −4 mL/s at 68 mmHg | 153 (80) mmHg | 14.5 mL (to 0.41 s; peak 167 mL/s) | −22.0 |
//! | 64^3 | funnel | open 0.75 | 5.0 | −7.8 (to 0.13 s) | −15 to −35 mL/s: not shut | — | — | — |
//! | 64^3 | funnel, no slits, posterior 1.9 | open 0.6 | 5.1 | −3.2 | as row 1 | stopped at 0.27 s | — | −5.3 by 0.27 s (row 1: −5.2) |
//! | 64^3 | funnel, no slits, anterior 2.4, posterior 1.2 | open 0.6 | 5.0 | −3.2 | as 0.6 | 142 (73) | 11.8 (to 0.38 s) | −29.0 |
//! | 64^3 | funnel narrowed to `free_edge_fraction` 0.55 | open 0.6 | 4.3 | −3.2 | as row 1 | 161 (80) | 17.1 (to 0.45 s) | −7.9 (stops by 0.38 s) |
//! | 96^3 | funnel | open 0.6 | 6.6 | −5.9 | −10 to −16 mL/s at 65 mmHg | 149 (123 at 0.34 s) | 13.7 (to 0.36 s; peak 221 mL/s) | −26.9 (to 0.36 s; 350 mL/s at 140 mmHg) |
//!
//! What this says:
//! - The open cusps let the most blood out of any valve built here (14.5 mL by 0.41 s against
//!   9.8 for the best closed build), but they do not close by coaptation. Under the backflow
//!   the bellies sag towards the ventricle and pull the free edges taut into straight chords
//!   between the posts (pictures of the valve's points at 0.1 and 0.25 s): the orifice stays
//!   about as built, 1.2 cm across. At 64^3 that is 4.8 h, and the cusps' forces, spread over
//!   the kernel's 4 h, plug it: the pressure falls from the aorta's to the ventricle's over
//!   ~1 cm through the open orifice (slices of the pressure field at 0.1 s), and the "seal"
//!   leaks 4 mL/s. Open it to 1.5 cm (6 h, `open_radius` 0.75) and it leaks 15–35 mL/s; refine
//!   to 96^3 (7.2 h) and it leaks 10–16 mL/s. The same plugging makes it stenotic in systole:
//!   70–80 mmHg across it at 150 mL/s, an effective orifice of ~0.37 cm^2 of the 1.13 built;
//!   at 96^3 the gradient falls to ~26 mmHg and the aorta reaches 123 mmHg.
//! - The mitral funnel is the larger loss: in systole the anterior leaflet swings up into the
//!   ring plane while the posterior one hangs along the wall, and 130–280 mL/s flow back
//!   through the crescent between them at 140 mmHg (−22 mL by 0.41 s; at 96^3 350 mL/s, −27 mL
//!   by 0.36 s: a finer grid does not close it). Closing the commissural slits does not change
//!   it; a longer anterior and shorter posterior leaflet make it worse. A funnel narrowed to a
//!   1.43 cm orifice (5.7 h) leaks 7.9 mL and stops leaking by 0.38 s, the same kernel-wide
//!   plug as the aortic cusps', at the cost of a smaller kick (4.3 mL). With it the cavity goes
//!   from 120.4 mL (0.135 s) to 93.8 mL (0.427 s): an ejection fraction of 0.22, against the
//!   goal's 0.45–0.70.
//!
//! ## Free-edge slack and stiffer cusps (probes of 2026-12-20, later)
//!
//! `aortic_valve.free_edge_slack` (default 0.01) makes the free edges of cusps built open
//! longer than the `2 r_a` that closing takes, so that they could meet with an overlap; longer
//! edges dip deeper and need taller posts (`cusp_height` 2.2). Probes as above, all with the
//! mitral funnel narrowed to `free_edge_fraction` 0.55 (the last 64^3 row of the table
//! above, `aortic fwd` 17.1 mL by 0.45 s, is their baseline), `ib run` with one or two
//! threads, `kick` here the forward mitral volume at 0.16 s:
//!
//! | aortic | kick | aortic 0–0.2 s | leak once shut | peak LV (aorta) | aortic fwd | mitral back |
//! |---|---|---|---|---|---|---|
//! | open 0.6, slack 0.3 | 4.0 mL | −4.3 mL | −6 mL/s at 70 mmHg | 159 (71) mmHg | 18.8 mL (to 0.435 s; peak 194 mL/s) | −8.6 mL |
//! | open 0.75, slack 0.3 | 2.5 | −10.3 | −20 to −25 mL/s: not shut | stopped at 0.24 s | — | — |
//! | open 0.45, slack 0.3 | 4.7 | −2.9 (to 0.16 s) | −3 mL/s | stopped at 0.18 s | — | — |
//! | open 0.6, slack 0.3, fibers 1e7 and cross 5e6 dyn/cm (5x, 10x) | 4.0 | −5.6 | −14 mL/s | stopped at 0.2 s | — | — |
//!
//! The first row run through a whole beat (`end_time` 0.9 s, one thread; to 0.435 s it is
//! the same run bit for bit), over 0–0.833 s: the cavity goes from 121.4 mL (0.139 s) to
//! 93.1 mL (0.420 s), an ejection fraction of 0.23; the aortic valve passes 19.1 mL forward
//! and 16.8 mL back (regurgitant fraction 0.88), the mitral valve 15.2 forward and 12.0 back
//! (0.79); the cavity and the meters agree to 0.73 mL at worst (2.6% of the 28.3 mL stroke).
//! Once the cusps have opened they do not seal again: 25–70 mL/s flow back through the
//! aortic valve through the whole diastole, at 40–60 mmHg, so the ventricle refills mostly
//! from the aorta (the first closing, from the built state, leaked 4–6 mL/s).
//!
//! What this says:
//! - Slack does not let the cusps coapt. Rendered at 0.1 s (the valve's points), the free
//!   edges of every probe have moved *outwards*: each hangs in a U between its posts in the
//!   vertical plane through them, so seen from above the orifice is a triangle whose sides lie
//!   `r_a cos 60 deg = 0.5 r_a` from the axis, wider than the three-lobed 0.45 r_a orifice
//!   built. The bellies are pushed towards the ventricle, whatever the stiffness (the stiffer
//!   cusps only leak more).
//! - The likely cause: the pocket between each cusp and the aortic wall does not fill. Its
//!   entrance, between the free edge and the wall, is at most `r_a - r_e` wide: 0.55 cm (2.2 h)
//!   at open 0.45, 1 h at open 0.75, and fluid within a kernel width of the cusp moves with it.
//!   Without fluid entering the pocket the cusp cannot swing in, and the load left is the
//!   aorta-to-ventricle pressure difference on the valve as a whole, which pushes it down. A
//!   trapped pocket also explains why the cusps do not open wider than built in systole (the
//!   stenosis above).
//! - Next for the aortic valve: sinuses (the aortic wall bulging behind each cusp, as the
//!   sinuses of Valsalva do), so that the pockets have several h of room and an entrance the
//!   grid resolves (tried next).
//!
//! ## Sinuses of Valsalva (probes of 2026-12-20, session 14)
//!
//! `aorta.sinus_bulge` makes the aorta's wall bulge out behind each cusp, up to the posts'
//! height (`cusp_height`), by that fraction of the ring radius at the cusp's middle halfway
//! up (see the builder's `vessels::Sinus`); `aortic_valve.commissure_angle: 60` turns the
//! cusps so that a commissure, not a sinus, faces the mitral ring (at 0 the sinus would reach
//! into it, and the build refuses). Probes as the first row of the last table (open 0.6,
//! slack 0.3, `cusp_height` 2.2, narrowed mitral funnel, the muscle overrides), `ib run` on one
//! thread each, two at a time; the volumes integrate `q_aortic` by sign:
//!
//! | aortic | aortic 0–0.2 s | leak 0.1–0.16 s | peak flow (LV, aorta) | mean gradient at > 100 mL/s | net out 0.2 s to its peak | leak 0.56–0.7 s | to 0.7 s: fwd / back (RF), EF |
//! |---|---|---|---|---|---|---|---|
//! | last table's row 1 (commissure 0, no sinus) | −4.3 mL | −6 mL/s | 194 mL/s (159, 71 mmHg) | 75 mmHg | 18.8 mL | −27 mL/s | 19.1 / 14.8 (0.78), 0.23 |
//! | commissure 60, no sinus (to 0.54 s) | −4.2 | −5 | 187 (158, 71) | 74 | 18.2 | — | — |
//! | commissure 60, sinus 0.4 | −7.8 | −19 | 239 (159, 83) | 63 | 24.2 | −7 | 24.6 / 13.5 (0.55), 0.28 |
//! | commissure 60, sinus 0.4, open 0.45 | −4.4 | −10 | 217 (158, 82) | 64 | 21.9 | −5 | 22.1 / 8.7 (0.39), 0.25 |
//! | commissure 60, sinus 0.6 | −6.6 | −11 | 226 (158, 78) | 62 | 22.9 | −5 | 23.0 / 11.2 (0.48), 0.27 |
//!
//! The sinus-0.4 probe through a whole beat (`end_time` 0.9; to 0.7 s it is the same run bit
//! for bit), over 0–0.833 s: the aortic valve passes 24.6 mL forward and 14.8 back
//! (regurgitant fraction 0.60, against 0.88 without sinuses), 8.2 mL of it back before the
//! ejection (0–0.25 s, the closing from the open build) and 6.6 mL after it (12.2 without);
//! 7–9 mL/s leak back through the diastole at 48–54 mmHg (14–27 without). The mitral valve
//! passes 17.0 forward and 13.2 back (0.78); the cavity goes from 123.8 mL (0.137 s) to 89.4
//! mL (0.414 s), an ejection fraction of 0.28; the cavity and the meters agree to 0.43 mL at
//! worst (1.2% of the 34.4 mL stroke).
//!
//! The open-0.45 probe through a whole beat the same way: aortic 22.1 mL forward, 9.4 back
//! (0.43; 4.6 mL before the ejection, 4.8 after), 5–6 mL/s back through the diastole at
//! 51–63 mmHg; mitral 16.3 forward, 11.5 back (0.71); ejection fraction 0.25 (121.6 to 90.9
//! mL); bookkeeping within 0.35 mL (1.1% of the 30.7 mL stroke). This build was shipped as
//! `cases/heart_left_sinus.ron` (`ib run` on it was this probe; session 15 moved its vein
//! sources deeper, below). The two 0.9 s runs took 29
//! and 23 minutes on one thread (21–27 minutes per beat), each with another probe on the
//! other core.
//!
//! What this says:
//! - The pockets now fill: a slice through a cusp's middle at 0.1 s has the aortic pressure
//!   (60+ mmHg) down inside the sinus to the ring, with the drop across the cusp, where
//!   without sinuses it ran across the pocket's mouth. In systole the cusps open wider: the
//!   peak flow rises by a quarter and the mean gradient falls from 74–75 to 63–64 mmHg (still
//!   stenotic); after the ejection the valve leaks 7–9 mL/s through the diastole, against
//!   14–27 without sinuses.
//! - The free edges still do not coapt. Seen from above at 0.6 s they run in straight chords
//!   between the posts, a triangular orifice as before; what holds the pressure is again the
//!   kernel-wide plug of the cusps' spread forces, now with the load taken across the cusps.
//! - The first closing, from the open build against the Windkessel's 80 mmHg, leaks more with
//!   sinuses (19 mL/s against 5–6; perhaps because the bigger pockets take longer to fill,
//!   which these probes do not show). The smaller orifice (open 0.45) halves that and keeps
//!   most of the gain in systole: of the builds so far it has the lowest aortic regurgitant
//!   fraction over a first beat, 0.43, half of it from that first closing.
//! - The mitral valve is now the larger loss: 7.7 mL back in 0.2–0.44 s (sinus 0.4), a
//!   regurgitant fraction of 0.78 over the beat.
//! - The shipped case keeps the closed build: its quick form checks that the closed valve
//!   holds the aorta in the first 0.2 s (> −1 mL), which no open build does (−4 to −8 mL).
//!
//! What remains: valves whose closed state the flow can reach at a resolution where the
//! closed slit is not a kernel-wide plug. The sinuses help the aortic cusps but do not make
//! them coapt; a first beat that does not start with the open cusps' closing (a run started
//! at end-systole, or from a checkpoint of a previous beat) would show the regurgitation
//! that remains. Candidates: cusps with radial fibers that keep the
//! bellies from sagging, so the backflow swings the free edges in instead of pulling them
//! taut; mitral leaflets whose closed shapes meet (the posterior one reaching the anterior's
//! free edge); a grid locally refined at the valves. Then the three-beat run. A 64^3 beat
//! costs ~22 minutes at 0.078 s per step; the 96^3 probe ran 0.36 s in 30 minutes (two
//! threads, the machine shared), ~70 minutes per beat.
//!
//! ## Three beats (2026-12-23, session 15)
//!
//! `cargo xtask validate heart` (this full form, on `heart_left_sinus.ron`, one thread:
//! `RAYON_NUM_THREADS=1`, a second job on the other core for part of it): 50000 steps in
//! 4219 s, 1406 s per beat (0.084 s per step), stable (largest velocity 914 cm/s, CFL 0.18),
//! Reynolds number 3325 (42.6 cm/s mean through the 2.6 cm mitral ring). Per beat:
//!
//! | beat | EDV / ESV (EF) | mitral fwd / back | aortic fwd / back | peak LV | aorta | veins in | aortic sink |
//! |---|---|---|---|---|---|---|---|
//! | 1 | 121.6 / 90.9 mL (0.25) | 16.3 / 11.6 mL | 22.1 / 9.4 mL | 158 mmHg | 0–86 mmHg | 9.0 mL | −10.5 mL |
//! | 2 | 109.4 / 75.3 (0.31) | 15.4 / 19.8 | 15.0 / 4.7 | 136 | 34–54 | 0.1 | −11.0 |
//! | 3 | 94.5 / 61.1 (0.35) | 17.8 / 25.7 | 8.6 / 3.7 | 98 | 22–35 | −0.1 | −5.6 |
//!
//! (`veins in` and `aortic sink` integrate `s_vein_*` and `s_aorta` of `diagnostics.csv`
//! over the beat.) Metrics: `ejection_fraction` 0.353 (fails, goal 0.45–0.70),
//! `aortic_regurgitant_fraction` 0.429 and `mitral_regurgitant_fraction` 1.44 (fail),
//! `volume_bookkeeping_error` 0.0157 (passes), `pv_loop_closure` 0.373 (fails),
//! `stroke_work` 3.37e6 erg (passes).
//!
//! What this says: **the heart drains.** After the first beat the pulmonary veins deliver
//! nothing (0.1 and −0.1 mL a beat) while the Windkessel goes on draining the aorta, so the
//! ventricle, the aortic pressure and the stroke shrink beat by beat, the loop cannot close,
//! and the rising EF is the smaller heart's. The pressure at the vein sources, which sit half
//! a vein radius (0.275 cm, 1.1 h) below the caps, read from the `fluid_*.vti` snapshots of
//! the run (trilinear between cell centres), is 11–18 mmHg all beat, against 1–7 mmHg halfway
//! down the veins and the LA gauge's −5 to 11: the source sits in a pressure spike at the
//! anchored cap (where the anchors and the tube's tension meet), and a reservoir of 10 mmHg
//! behind 40 dyn s/cm^5 sees no drop to drive its flow. Mitral backflow over forward above 1
//! is the same loss seen at the valve: with no venous return the atrium refills from the
//! ventricle.
//!
//! `pulmonary_veins.source_depth: Some(0.75)` (the sources halfway down the 1.5 cm veins)
//! over the first beat (`ib run` on the case with it and `end_time: 0.9`): veins in 17.8 mL
//! (against 9.0), aortic sink −9.6 mL; EF 0.26 (121.5 to 89.6 mL), aortic 21.7 / 10.0 (RF
//! 0.46), mitral 18.5 / 12.5 (0.67). The atrium holds 53 mL at the end of the ejection (46
//! without) at 3.5–4.7 mmHg through diastole (1.2–2.7), but the ventricle fills no faster
//! (102.5 mL at 0.66 s against 102.1): the narrowed mitral funnel passes only ~18 mL/s at a
//! 4–5 mmHg gradient, its orifice (2.9 h across at 64^3) the same kernel-wide plug as the
//! aortic cusps'. The run binary includes this session's fused FFT pass (round-off
//! differences only).
//!
//! `cases/heart_left_sinus.ron` now has `source_depth: Some(0.75)`: the full form's next run
//! is of that build. Two beats of it (`ib run` with `end_time` 1.7, one thread, the
//! machine shared for part of it): beat 2 EDV 112.5 / ESV 74.3 mL (EF 0.34; 0.31 before),
//! aortic 13.8 / 5.6 mL (RF 0.40; 0.31), mitral 21.1 / 24.8 (1.17; 1.29), peak LV 133 mmHg,
//! aorta 33–52; veins in 3.4 mL (0.1), aortic sink −9.3 (−11.0). Better, and still draining.
//! Each source's law (10 mmHg behind 40 dyn s/cm^5 per vein) puts 9.7–10.0 mmHg at the
//! source while the atrium sits at −5 to 6 mmHg; from the per-vein flows (0.7–11 mL/s), the
//! path from source to atrium costs 1800 (first systole) to 8100 (second beat) dyn s/cm^5 per
//! vein, 45–200 times the reservoir's own resistance and ~2000 times Poiseuille's for a
//! 0.55 cm tube: at 2.2 h in radius the veins are plugged by their own kernel-wide walls, and
//! more so in the second beat. So the cap's spike was half the story (moving the sources
//! doubled the first beat's return); the veins' own resistance is the rest.
//!
//! What remains, in order: venous return that balances the aortic drain (sources clear of
//! the caps, wider or shorter veins); a mitral orifice the grid resolves (the funnel is
//! stenotic in filling and leaks in systole); then the valves' coaptation.
//!
//! ## Wide veins, and the mitral valve that now fails (2026-12-23, session 16)
//!
//! Probes to 0.5 s (`ib run` on `heart_left_sinus.ron` with `pulmonary_veins` overrides, one
//! thread, two runs at a time). Venous return by 0.5 s, and each vein's path resistance
//! from its source to the atrium over 0.2–0.4 s (the source's pressure, from its law, minus
//! the LA gauge, over the vein's flow):
//!
//! | veins | return by 0.5 s | path resistance per vein |
//! |---|---|---|
//! | 4, radius 0.55 cm, length 1.5, source 0.75 below the cap (the case before) | 14.8 mL | 1850–1880 dyn s/cm^5 |
//! | 4, radius 0.55, length 0.75, source 0.4 below the cap | 13.4 | 1570–2210 |
//! | 2, radius 0.75 (3 h), length 1.5, source 0.75 below the cap | 27.2 | 260–360 |
//!
//! Halving the length changes nothing; widening the veins from 2.2 h to 3 h cuts the
//! resistance 5–7 times (close to the fourth power of a lumen one h narrower than the vein,
//! (0.5 / 0.3)^4 = 7.7). The resistance sits where the flow enters the kernel-wide walls, not
//! along them. Two veins of 0.75 cm (two fit on the roof up to 0.78 cm with its clearances) are
//! in the shipped case now.
//!
//! Three beats of it (`RAYON_NUM_THREADS=1 cargo xtask validate heart`, the machine otherwise
//! running one or two probes): 50000 steps in 3741 s, **1247 s per beat** (0.075 s per
//! step), stable (largest velocity 905 cm/s, CFL 0.18), Reynolds number 5108 (65.5 cm/s mean
//! through the 2.6 cm mitral ring). Per beat (`veins in`, `aortic sink` and the LA pressure
//! from `diagnostics.csv`):
//!
//! | beat | EDV / ESV (EF) | mitral fwd / back | aortic fwd / back | peak LV | aorta | veins in | aortic sink | LA mean (range) |
//! |---|---|---|---|---|---|---|---|---|
//! | 1 | 122.1 / 82.2 mL (0.33) | 21.8 / 21.2 mL | 20.7 / 8.7 mL | 154 mmHg | 0–81 mmHg | 27.5 mL | −9.6 mL | 3.8 (−4.9 to 11.9) mmHg |
//! | 2 | 107.1 / 64.4 (0.40) | 24.7 / 31.7 | 11.7 / 4.8 | 115 | 32–53 | 0.0 | −7.6 | 6.2 (−5.4 to 16.3) |
//! | 3 | 97.6 / 53.3 (0.45) | 39.1 / 37.8 | 7.6 / 4.1 | 84 | 20–33 | −2.4 | −4.3 | 6.7 (−3.9 to 16.9) |
//!
//! Metrics: `ejection_fraction` 0.454 (passes, but read on: of its 44.3 mL stroke 37.8 go
//! back through the mitral valve and 7.6 out of the aorta), `aortic_regurgitant_fraction`
//! 0.54 and `mitral_regurgitant_fraction` 1.29 (fail), `volume_bookkeeping_error` 0.018,
//! `pv_loop_closure` 0.041 and `stroke_work` 4.01e6 erg (pass).
//!
//! What this says: the veins now return blood, but only in the first beat. From the second
//! beat on, the mitral backflow (32–38 mL a beat) fills the atrium from the ventricle; its
//! pressure peaks at 16–17 mmHg in systole, above the veins' 10 mmHg, so the veins take back
//! in systole what they give in diastole (net 0.0 and −2.4 mL), and the heart drains through
//! the Windkessel as before. The mitral valve is what fails now. The VTK snapshots of the run
//! at 0.25 and 0.35 s (points of the valve in a 0.4 cm slab through its axis, and seen from
//! the atrium) show the leaflets swung up flat into the ring's plane around an open central
//! hole about 1 by 0.5 cm, not meeting; meanwhile the ventricle lengthens in systole (its
//! z-extent from 7.65 to 9.37 cm, the apex 1.66 cm down by 0.35 s) instead of shortening
//! along its axis as a heart does, and the papillary tips go down with it.
//!
//! Mitral probes on this build to 0.45 s (`ib run` with `heart.params` overrides; `back` the
//! mitral volume backward from 0.16 s, `kick` forward before it):
//!
//! | override | back | kick | LV z-extent at its peak |
//! |---|---|---|---|
//! | none (the validation's first 0.45 s) | 19.3 mL | 6.9 mL | 9.37 cm |
//! | `ventricle: (helix_endocardium: 75, helix_epicardium: -75)` | 21.7 | — | 8.91 |
//! | `mitral_valve: (anterior_length: 2.6, posterior_length: 2.1)` | 16.3 | 7.4 | — |
//! | `mitral_valve: (commissure_length: 1.2, coaptation_depth: 1.2)` | 6.6 | 5.0 | 9.42 |
//!
//! More axial fibers shorten the systolic lengthening by a quarter and change the leak by
//! nothing useful; leaflets 30% longer leak 16% less. The wider funnel of the defaults
//! (`free_edge_fraction: 0.75`; `ib run` to 1.43 s) fills better and leaks more: beat 1
//! mitral 32.7 / 27.7 mL, beat 2 25.0 / 47.0 mL (EF 0.49, aortic 11.1 / 4.6 mL). None of
//! these closes the valve: at 64^3 the ring is 5.2 h in radius and the leaflets' folds cannot
//! be finer than the kernel.
//!
//! The chordae are what matters most. In early systole the ring rises ~0.9 cm against the
//! papillary tips (the valve's z-range from 5.76–9.51 to 5.87–10.39 cm at 0.25 s), so
//! chordae whose slack lets the free edge reach 0.6 cm below the ring let it reach the ring's
//! plane. Holding it 1.2 cm below (`coaptation_depth: 1.2`, with `commissure_length: 1.2`,
//! which the depth may not exceed) keeps the free edges turned down into a slit about 0.4 cm
//! wide: 6.6 mL back by 0.45 s instead of 19.3, at most 48 mL/s back at the 0.05 s samples instead of 186. Its
//! whole first beat (`ib run`, `end_time` 0.9): EDV 120.0 / ESV 90.6 mL (EF 0.25), mitral
//! 19.0 / 8.3 mL (RF 0.44, against 0.97), aortic 24.2 / 9.3 mL (0.38; net 14.9 mL out
//! against 12.0), venous return 28.4 mL, 107.8 mL in the ventricle at the beat's end
//! (against 100.6). It is in the shipped case now; its three beats are below (session 17).
//!
//! What remains, in order: the three beats of the deeper chordae; a mitral valve that seals
//! under 100+ mmHg (its RF is still 0.44: leaflets that meet over a coaptation zone a kernel
//! wide, or a finer grid at the valve); the ventricle's systolic lengthening; then the
//! aortic cusps' coaptation.
//!
//! ## Three beats of the deeper chordae; the ventricle's motion; the slot; the choked veins (2026-12-23, session 17)
//!
//! `RAYON_NUM_THREADS=1 cargo xtask validate heart` on the shipped case (deeper chordae),
//! one or two probes on the other core: 50000 steps in 3502 s, **1167 s per beat** (0.070 s
//! a step), largest velocity 1144 cm/s at 0.369 s (CFL 0.229: stable, but above the check's
//! 1000), Reynolds number 2003 (25.7 cm/s peak mean through the ring: the filling is weak).
//!
//! | beat | EDV / ESV (EF) | mitral fwd / back | aortic fwd / back | peak LV | aorta | veins in | aortic sink | LA mean (range) |
//! |---|---|---|---|---|---|---|---|---|
//! | 1 | 120.0 / 90.6 mL (0.245) | 19.1 / 8.4 mL | 24.2 / 9.3 mL | 157 mmHg | 0–87 mmHg | 28.4 mL | −12.5 mL | 2.9 (−5.4 to 12.0) mmHg |
//! | 2 | 113.5 / 88.4 (0.221) | 14.8 / 8.0 | 17.8 / 4.9 | 152 | 36–60 | 4.9 | −13.9 | 3.8 (−4.9 to 14.9) |
//! | 3 | 106.9 / 79.7 (0.255) | 12.8 / 12.6 | 15.1 / 4.5 | 140 | 26–41 | 3.0 | −11.7 | 4.0 (−5.2 to 14.3) |
//!
//! Metrics: `ejection_fraction` 0.255, `aortic_regurgitant_fraction` 0.297,
//! `mitral_regurgitant_fraction` 0.987, `volume_bookkeeping_error` 0.034 (relative to a
//! stroke of 27.2 mL), `pv_loop_closure` 0.382 and `max_velocity` fail; `stroke_work` 3.82e6
//! erg passes. Against the chordae for 0.6 (above) the valve lets 8–13 mL a beat back instead
//! of 21–38 and the net aortic output per beat is 14.9 / 12.9 / 10.6 mL instead of 12.0 /
//! 6.9 / 3.5 (the aorta holds 26–41 mmHg instead of 20–33), so it is the better pump; the
//! metrics read worse because less blood comes in (mitral forward 19 → 15 → 13 mL) and the
//! ejection fraction no longer counts a large backflow. The shipped case keeps it.
//!
//! **The ventricle does not lengthen; it is pushed.** Displacements of the ventricle's points
//! against their built positions (the validation's VTK, read with numpy): with the default
//! pericardial support (`support_stiffness` 2e5 dyn/cm in all) the whole ventricle goes
//! down and tilts in systole, by 0.35 s the base's points (top 1 cm) by (−0.83, −1.54) cm in
//! (x, z) and the apex's (bottom 0.7 cm) by (+0.72, −0.86): the z-extent read as
//! lengthening (session 16) is this tilt and the base plate's bulge, while the base moves
//! 0.68 cm *towards* the apex. The push is the aortic column's: the aorta's anchored cap
//! holds the ventricle's pressure on the aortic ring's area (~150 mmHg on 3.1 cm^2, ~6e5
//! dyn, an estimate), which the support alone would yield 3 cm to; it acts on the aortic
//! side, so the ventricle tilts. Ten times the support (probe to 0.45 s,
//! `support_stiffness: 2.0e6`) holds it: base
//! (−0.08, −0.28), apex (−0.03, +0.18), a 0.46 cm systolic shortening of the long axis, as
//! a heart does, at the price of 17.8 mL of aortic ejection by 0.45 s instead of 24.1 (the
//! tethers hold the epicardium where it was built, so they resist the contraction too). The
//! flat base plate between the rings bulges up 1.2 cm in systole (a membrane of 1e6 dyn/cm
//! under 150 mmHg over 2–3 cm).
//!
//! **The mitral leak is a slot.** Mitral probes to 0.45 s (`ib run` with `heart.params`
//! overrides on the shipped case; `back` the mitral backflow after 0.16 s; the shipped case
//! 6.6 mL):
//!
//! | override | back | aortic fwd | peak LV |
//! |---|---|---|---|
//! | `mitral_valve: (anterior_length: 2.6, posterior_length: 2.1)` | 7.8 mL | 23.4 mL | 156 mmHg |
//! | `ventricle: (base_stiffness: 1.0e7)` | 6.8 | 28.9 | 185 |
//! | `ventricle: (support_stiffness: 2.0e6)` | 6.3 | 17.8 | 162 |
//! | `ventricle: (support_stiffness: 2.0e6, base_stiffness: 1.0e7)` | 6.7 | 21.0 | 193 |
//! | `mitral_valve: (commissure_length: 1.5, coaptation_depth: 1.5, anterior_length: 2.4, posterior_length: 2.0)` | 7.6 by 0.36 s (stopped; the shipped case has its 6.6 by then) | — | — |
//! | `mitral_valve: (belly_chordae: 0.5)` (a second row of chordae halfway down each leaflet, new) | 6.4 | 24.2 | 158 |
//!
//! None of them moves the leak. In every one the closed valve, seen from the atrium, is a
//! dome with a slot ~1.6 cm long and 0.3–0.5 cm (1.2–2 h) wide between the free edges, whose
//! lips turn down only ~0.3–0.4 cm. A force balance (an estimate) says why: the dome's tension (`p R / 2`,
//! ~1.5e5 dyn/cm for a curvature radius ~1.5 cm at 150 mmHg) pulls each lip away from the
//! other, and the only force pressing them together is the ventricle's pressure on the lips'
//! outer faces, `p h_c` per unit length for lips `h_c` deep: they meet only if `h_c > R / 2`,
//! ~0.75 cm, about twice what these leaflets turn down. Chordae to the belly as well as to
//! the free edge (`belly_chordae`, built for this) leave the dome and the slot as they were
//! (the VTK at 0.25–0.4 s). Next: leaflets built with a coaptation zone (lips ~0.75 cm deep,
//! meeting as built), or a finer grid at the valve.
//!
//! **The veins are choked at their sources, not at the atrium.** In diastole the veins give ~0
//! (−9 to +6 mL/s from 0.65 s on, 0.05 s samples of beat 1) while the atrium sits at 4–5 mmHg
//! under their 10 mmHg reservoir. The fluid's VTK (`fluid_*.vti`, steps 14000, 30000, 46000)
//! shows the veins' lumen at 4.7–5.5 mmHg away from the sources, like the atrium, but the
//! kernel-weighted pressure at each source (what its law reads) is 9.9–10.2 mmHg: the pressure
//! rises over ~1 cm around each source, and from 0.3 s on a local maximum of 22–43 mmHg sits
//! 0.3 cm from it on the two veins' facing walls (0.2 cm apart, closer than a kernel), which
//! crumple where they meet the roof (vein and atrium points within 0.02–0.15 cm of it). The
//! source strength is smooth at step resolution (a run with a row every step to 0.12 s), so
//! this is not a coupling oscillation. Veins 10 times stiffer (`pulmonary_veins:
//! (fiber_stiffness: 2.0e6, cross_stiffness: 1.0e6)`, `ib run` of the first beat) keep their
//! walls straight and deliver 12–33 mL/s from 0.65 s on, 31.6 mL by 0.9 s against 27.7, but
//! their sources still read 9.5–9.8 mmHg: what remains is the source's own near field in a vein
//! 3 h wide, 4–5 mmHg at ~15 mL/s, some 350–450 dyn s/cm^5 per vein against the law's 40 (near
//! the path resistances measured in session 16). Longer veins (`length: 2.5`, the source 1.25
//! below the cap) return less (26.6 mL). So the heart drains because the veins can barely
//! deliver after the first beat, whatever the mitral valve does; a source law that reads the
//! lumen's pressure (a gauge away from the source) instead of the kernel-weighted pressure at
//! the source is the next thing to try.
//!
//! ## Wide stiff veins and the default mitral funnel (2026-12-24, session 18)
//!
//! **The veins' choke is the walls' kernel zone, not the source.** Along the axis of a vein
//! of the stiff-vein probe above (`pulmonary_veins: (fiber_stiffness: 2.0e6, cross_stiffness:
//! 1.0e6)`, its fluid VTK at 0.7 and 0.8 s, trilinear samples every 0.25 cm from the cap) the
//! pressure is 9–10 mmHg from the cap down to the source (0.75 cm) and falls to the atrium's
//! 5.5 over the next 0.75 cm, the vein's lower half, where it meets the atrium; the walls stay
//! round (smallest radius 0.63–0.76 cm at every row, VTK every 0.1 s) and nothing stands in the lumen. At 0.7 s the
//! flow leaves as a jet of 60–70 cm/s on the axis while each vein carries ~10 mL/s: an
//! effective core of ~0.15 cm^2 of the 1.77 built, and `rho w^2` (4500 dyn/cm^2) accounts
//! for most of the 5300 dyn/cm^2 lost. Fluid within a kernel's reach (2 h) of a wall moves
//! with it, so a vein of radius 3 h passes its flow through a core of radius ~1 h, as the
//! mitral funnel and the aortic cusps do (above). The earlier reading (the source's own near
//! field) was wrong.
//!
//! Probes (`ib run` on the case with `heart.params` overrides, `end_time` 0.9 or 1.7, one
//! thread each, two at a time). *Path* is the median over 0.55–0.83 s of `(P - R Q - p_la) /
//! Q` per vein (`Q` > 2 mL/s; the law's `P - R Q` is what its source reads), from the
//! diagnostics:
//!
//! | veins | atrium | mitral `free_edge_fraction` | veins in by 0.833 s | path, dyn s/cm^5 | LV at 0.833 s | LA at 0.833 s (its pressure) |
//! |---|---|---|---|---|---|---|
//! | radius 0.75 (the case; the three-beat run above) | radius 2.1, roof 1.75 | 0.55 | 28.4 mL | 407 | 107.8 mL | 52.0 mL (4.2 mmHg) |
//! | 0.75, 10x stiffer | 2.1, 1.75 | 0.55 | 31.2 | 590 | 108.0 | 55.5 (6.0) |
//! | 1.0 | 2.4, 2.25 | 0.55 | 66.9 | 425 | 109.2 | 100.0 (6.8) |
//! | 1.0, 10x stiffer | 2.4, 2.25 | 0.55 | 79.4 | 62 | 111.1 | 107.4 (8.3) |
//! | 1.0, 10x stiffer | 2.4, 2.25 | 0.65 | 81.1 | 62 | 115.4 | 104.4 (8.1) |
//! | 1.0, 10x stiffer | 2.4, 2.25 | 0.75 (the default) | 82.5 | 62 | 120.1 | 101.0 (7.9) |
//!
//! Wide veins need the stiff walls (the soft ones lose most of the gain); wide stiff veins cut
//! the path ~7 times and return three times as much. The atrium then fills to 100–107 mL and
//! sits at ~8 mmHg through diastole while the ventricle, at ~0 mmHg, fills at only 25–40
//! mL/s: the narrowed mitral funnel (0.55) is the next choke. Its orifice, ~1.3 cm between the
//! free edges (5 h), carries a jet of 110–130 cm/s (the VTK at 0.7 s, at the free edges' level) with a net 24–36 mL/s through horizontal
//! planes there: an effective orifice of
//! ~0.2–0.3 cm^2, a severe stenosis, `rho w^2 / 2` ~ 6 mmHg of the 8 across it. Over two
//! beats (`end_time` 1.7):
//!
//! | build | beat | EDV / ESV (EF) | aortic fwd / back | mitral fwd / back | peak LV | aorta |
//! |---|---|---|---|---|---|---|
//! | the case before (three-beat run above) | 1 | 120.0 / 90.6 mL (0.245) | 24.2 / 9.3 mL | 19.1 / 8.4 mL | 157 mmHg | 6–87 |
//! | | 2 | 113.5 / 88.4 (0.221) | 17.8 / 4.9 | 14.8 / 8.0 | 152 | 36–60 |
//! | wide stiff veins, mitral 0.65 | 1 | 121.0 / 91.1 (0.247) | 23.8 / 9.6 | 26.9 / 7.8 | 158 | 6–84 |
//! | | 2 | 122.3 / 93.8 (0.233) | 21.3 / 5.8 | 21.3 / 8.0 | 164 | 37–59 |
//! | wide stiff veins, mitral 0.75 | 1 | 121.6 / 91.2 (0.250) | 24.1 / 9.8 | 32.1 / 8.2 | 158 | 6–87 |
//! | | 2 | 127.8 / 92.3 (0.278) | 23.0 / 6.0 | 25.0 / 12.8 | 168 | 38–60 |
//!
//! The last is `cases/heart_left_sinus.ron` now: the heart no longer drains (EDV 121.6 →
//! 127.8 mL against 120.0 → 113.5) and puts out 17.0 mL net in the second beat against 12.9.
//! The wider funnel leaks more in systole (12.8 mL against 8.0), as its narrowing was meant
//! to prevent, but the narrowed one's regurgitant fraction was 0.54 already. The atrium holds
//! ~100 mL (a dilated one; 40–60 mL in a healthy adult) because it fills at 8 mmHg against
//! a mitral orifice that still passes far less than a resolved one would.
//!
//! **The aortic cusps do not open past their build.** In the same probes the smallest
//! distance of the cusps' points from the ring's axis is 0.45 cm as built and 0.45, 0.40
//! and 0.33 cm at 0.3, 0.4 and 0.5 s: in systole the orifice stays the built one, 0.45 of
//! the ring radius (1.8 h), and the ventricle peaks at 157–168 mmHg against an aorta at 84–87 (beat 1) and
//! 59–60 (beat 2): most of the ventricle's pressure goes into the jet.
//! Cusps built open to 0.6 of the ring radius instead (`aortic_valve: (open_radius: 0.6)` on
//! the new case, `ib run` of the first beat) are drawn in to 0.48 cm at 0.3 s and 0.46 at
//! 0.4 s, the orifice of the 0.45 build; the ventricle peaks at 160 mmHg against an aorta at
//! 81, and the valve ejects 25.5 mL forward but lets 14.0 back (RF 0.55, against 24.1 / 9.8).
//! Whatever the build, the cusps in systole leave the same ~0.45 cm orifice (1.8 h); at this
//! grid the stenosis is the kernel's, as the mitral funnel's and the veins' chokes are.
//!
//! **Three beats of the new case** (`RAYON_NUM_THREADS=1 cargo xtask validate heart`, a
//! `.ci/run`, then a probe, on the other core): 50000 steps in 3774 s, 1258 s per
//! beat (0.075 s a step, 59959 points), the largest velocity 915 cm/s (CFL 0.183; the check's
//! 1000 passes now, 1144 before), Reynolds number 3480 (peak mean mitral velocity 44.6 cm/s
//! over the 2.6 cm ring):
//!
//! | beat | EDV / ESV (EF) | mitral fwd / back | aortic fwd / back | peak LV | aorta | veins in | LA mean (volume) |
//! |---|---|---|---|---|---|---|---|
//! | 1 | 121.6 / 91.2 mL (0.250) | 32.1 / 8.2 mL | 24.1 / 9.8 mL | 158 mmHg | 0–87 | 82.5 mL | 4.9 mmHg (45–109 mL) |
//! | 2 | 127.8 / 92.3 (0.278) | 25.0 / 12.8 | 23.0 / 6.0 | 168 | 38–60 | 27.0 | 7.7 (85–129) |
//! | 3 | 123.2 / 80.3 (0.348) | 22.2 / 25.6 | 17.5 / 5.6 | 150 | 27–47 | 3.4 | 8.2 (100–136) |
//!
//! Metrics: `ejection_fraction` 0.348, `aortic_regurgitant_fraction` 0.322,
//! `mitral_regurgitant_fraction` 1.157, `volume_bookkeeping_error` 0.067, `pv_loop_closure`
//! 0.355: fail; `max_velocity` 915 cm/s and `stroke_work` 6.75e6 erg (0.675 J, against
//! 0.382): pass. Against the three beats of the case before (above): the ventricle keeps its
//! volume (EDV 121.6 / 127.8 / 123.2 mL against 120.0 / 113.5 / 106.9), the net aortic output
//! is 14.3 / 17.0 / 11.9 mL a beat (14.9 / 12.9 / 10.6) and the ejection fraction 0.25 / 0.28 /
//! 0.35 (0.25 / 0.22 / 0.26), but the wider mitral funnel leaks more (25.6 mL back in the third
//! beat, more than came in). The veins now fill the atrium in the first beat (82.5 mL); from
//! the second on the atrium, dilated to 100–136 mL and filled from both sides, sits at ~8 mmHg,
//! within 2 mmHg of the reservoir, and the veins give little (27.0, then 3.4 mL). What is left
//! is the valves: at 64^3 the mitral funnel either passes a kernel-wide jet (narrowed) or
//! leaks back (wide), and the aortic orifice stays ~1.8 h in systole, whatever the build.

mod metrics;
mod pictures;
mod record;

use super::Metric;
use super::metric::Check;
use super::util::load_case;
use ib::structure::TimeFunction;
use metrics::{
    MMHG, beat_range, bookkeeping_gap, complete_beats, edv_esv, loop_closure, regurgitant_fraction,
    stroke_work,
};
use record::{Record, Variant};
use std::path::Path;

/// The quick form's end: the atrial kick and the start of the ventricular contraction.
const QUICK_END: f64 = 0.2;

/// The quick form's case: valves built closed, so that the closed aortic valve's hold on the
/// aorta can be checked from the first step (cusps built open first have to close).
const QUICK_CASE: &str = "heart_left";

/// The full form's case: the best whole beat probed so far.
const FULL_CASE: &str = "heart_left_sinus";

/// Runs the validation.
pub fn run(quick: bool, out: &Path) -> anyhow::Result<Vec<Metric>> {
    let base = load_case(if quick { QUICK_CASE } else { FULL_CASE })?;
    let spec = base.heart.as_ref().expect("the heart case has a heart");
    let period = match spec.params.ventricle_activation {
        TimeFunction::Activation { period, .. } => period,
        _ => anyhow::bail!("the shipped heart's ventricle activation is periodic"),
    };
    let v = if quick {
        Variant {
            label: "quick".into(),
            cells: base.grid.cells[0] * 3 / 4,
            end_time: QUICK_END,
            sample_every: 0.002,
            snapshots: vec![("filling".into(), 0.1)],
            paraview_every: None,
        }
    } else {
        let last = 2.0 * period;
        Variant {
            label: "full".into(),
            cells: base.grid.cells[0],
            end_time: 3.0 * period,
            sample_every: 0.001,
            snapshots: vec![
                ("ejection".into(), last + 0.36),
                ("filling".into(), last + 0.68),
            ],
            paraview_every: Some(0.05),
        }
    };
    let rec = record::run(&base, &v, period, out)?;
    let m = rec.landmarks.as_ref().expect("the run keeps the landmarks");
    let h = (base.grid.upper[0] - base.grid.lower[0]) / v.cells as f64;
    let beats = rec.t.last().copied().unwrap_or(0.0) / period;
    let wall_per_beat = rec.wall_s / beats;
    println!(
        "   {} cells^3 (h = {h} cm), {} points, dt {:.1e} s, {} steps, {:.0} s wall: {:.0} s per beat ({:.3} s per step)",
        v.cells,
        rec.points,
        rec.dt,
        rec.steps,
        rec.wall_s,
        wall_per_beat,
        rec.wall_s / rec.steps as f64
    );
    let window = {
        let (lo, hi) = (base.grid.lower[0], base.grid.upper[0]);
        let c = m.mitral_ring.center;
        let half = 0.5 * (hi - lo) * 0.45;
        [
            [c[0] + 1.0 - half, c[2] - 1.2 * half],
            [c[0] + 1.0 + half, c[2] + 0.8 * half],
        ]
    };
    pictures::write(out, &rec, period, window)?;
    let rho = base.fluid.density.get();
    let mu = base.fluid.viscosity.get();
    let reynolds = rho * rec.max_mitral_velocity * 2.0 * m.mitral_ring.radius / mu;
    let mut out_metrics = vec![
        Metric::new(
            "max_velocity",
            rec.max_velocity,
            Check::AbsAtMost(1000.0),
            format!(
                "cm/s, largest |u| on the grid (stable run; CFL {:.3})",
                rec.max_velocity * rec.dt / h
            ),
        ),
        Metric::new(
            "reynolds_number",
            reynolds,
            Check::Report,
            format!(
                "rho U D / mu, U = {:.1} cm/s the peak mean velocity through the mitral ring, D = {:.1} cm",
                rec.max_mitral_velocity,
                2.0 * m.mitral_ring.radius
            ),
        ),
        Metric::new(
            "wall_s_per_beat",
            wall_per_beat,
            Check::Report,
            format!(
                "s of wall time per {period:.4} s beat ({} steps per beat; goal 1800 s on 64^3)",
                (period / rec.dt).round()
            ),
        ),
    ];
    out_metrics.extend(if quick {
        quick_metrics(&rec)
    } else {
        full_metrics(&rec, period)?
    });
    Ok(out_metrics)
}

/// The value of `x` at the last sample at or before `t`.
fn at(rec: &Record, x: &[f64], t: f64) -> f64 {
    let i = rec.t.iter().rposition(|&s| s <= t + 1e-12).unwrap_or(0);
    x[i]
}

fn quick_metrics(rec: &Record) -> Vec<Metric> {
    let systole = 0.16;
    let end = rec.t.last().copied().unwrap_or(0.0);
    let kick = at(rec, &rec.vq_mitral, systole);
    let aortic = at(rec, &rec.vq_aortic, end);
    let edv = rec.v_lv[0];
    vec![
        Metric::new(
            "mitral_volume_atrial_kick",
            kick,
            Check::AtLeast(1.0),
            format!(
                "mL through the mitral ring (forward > 0) over t = 0..{systole} s, the atrial contraction"
            ),
        ),
        Metric::new(
            "aortic_volume_diastole",
            aortic,
            Check::AtLeast(-1.0),
            format!(
                "mL through the aortic ring (forward > 0) over t = 0..{end:.2} s: the closed valve holds the aortic pressure"
            ),
        ),
        Metric::new(
            "volume_bookkeeping_error",
            bookkeeping_gap(rec) / edv,
            Check::AbsAtMost(0.01),
            format!(
                "largest |dV_lv - (V_mitral - V_aortic)| relative to the cavity's {edv:.1} mL (1% of it is 2% of a stroke at EF 0.5)"
            ),
        ),
    ]
}

fn full_metrics(rec: &Record, period: f64) -> anyhow::Result<Vec<Metric>> {
    let beats = complete_beats(rec, period);
    anyhow::ensure!(beats >= 3, "the full run covers {beats} beats, not 3");
    let last = beats - 1;
    let (edv, esv) = edv_esv(rec, period, last);
    let sv = edv - esv;
    for k in 0..beats {
        let (a, b) = edv_esv(rec, period, k);
        let r = beat_range(rec, period, k);
        let pmax = rec.p_lv[r.clone()]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let pa = &rec.p_aorta[r];
        println!(
            "   beat {}: EDV {a:.1} mL, ESV {b:.1} mL, EF {:.3}; mitral forward {:.1} / backward {:.1} mL, aortic forward {:.1} / backward {:.1} mL; peak LV {:.0} mmHg, aorta {:.0}..{:.0} mmHg",
            k + 1,
            (a - b) / a,
            rec.mitral_beats[k][0],
            rec.mitral_beats[k][1],
            rec.aortic_beats[k][0],
            rec.aortic_beats[k][1],
            pmax / MMHG,
            pa.iter().copied().fold(f64::INFINITY, f64::min) / MMHG,
            pa.iter().copied().fold(f64::NEG_INFINITY, f64::max) / MMHG,
        );
    }
    let worst = |beats_of: &[[f64; 2]]| {
        beats_of[1..beats]
            .iter()
            .map(|&b| regurgitant_fraction(b))
            .fold(0.0, f64::max)
    };
    let work = stroke_work(rec, period, last);
    Ok(vec![
        Metric::new(
            "ejection_fraction",
            sv / edv,
            Check::Between(0.45, 0.70),
            format!("last beat: EDV {edv:.1} mL, ESV {esv:.1} mL, stroke volume {sv:.1} mL"),
        ),
        Metric::new(
            "aortic_forward_volume",
            rec.aortic_beats[last][0],
            Check::Report,
            "mL forward through the aortic ring in the last beat",
        ),
        Metric::new(
            "aortic_regurgitant_fraction",
            worst(&rec.aortic_beats),
            Check::AbsAtMost(0.10),
            "backward / forward volume, worst beat after the first",
        ),
        Metric::new(
            "mitral_regurgitant_fraction",
            worst(&rec.mitral_beats),
            Check::AbsAtMost(0.10),
            "backward / forward volume, worst beat after the first",
        ),
        Metric::new(
            "volume_bookkeeping_error",
            bookkeeping_gap(rec) / sv,
            Check::AbsAtMost(0.02),
            "largest |dV_lv - (V_mitral - V_aortic)| over the run, relative to the last stroke volume",
        ),
        Metric::new(
            "pv_loop_closure",
            loop_closure(rec, period, last),
            Check::AbsAtMost(0.05),
            "last beat: change of V (p) over the beat relative to its V (p) range",
        ),
        Metric::new(
            "stroke_work",
            work,
            Check::AtLeast(0.0),
            format!(
                "erg, -loop integral p dV over the last beat ({:.3} J)",
                work * 1e-7
            ),
        ),
    ])
}
