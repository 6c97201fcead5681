//! Draw cost of OpenQMC's samplers per sample dimension: for every pixel of
//! a W x W tile and every sample index, DIMS / 4 domains of 4 dimensions
//! (new_domain(k).draw_sample::<4>()), the way a renderer draws them.
//! Usage: openqmc_peer SAMPLER SPP DIMS REPEATS, SAMPLER one of sobol, pmj,
//! lattice and their blue-noise variants sobolbn, pmjbn, latticebn.
//! Prints "SAMPLER ns_per_dimension spread checksum": the median of REPEATS
//! runs in process CPU time, the spread (max - min) / median ('!' above 25%).
use openqmc::{
    LatticeBnSampler, LatticeSampler, PmjBnSampler, PmjSampler, Sampler, SamplerImpl, SobolBnSampler,
    SobolSampler,
};
use std::hint::black_box;

/// Process CPU time in seconds (CLOCK_PROCESS_CPUTIME_ID, as ours): on a
/// shared machine the wall clock counts other processes' time too.
fn cpu_seconds() -> f64 {
    let mut t = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes one timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 + 1e-9 * t.tv_nsec as f64
}

const TILE: i32 = 16;

fn draw_all<T: SamplerImpl>(spp: i32, dims: i32) -> u32 {
    let mut sum = 0u32;
    for y in 0..TILE {
        for x in 0..TILE {
            for i in 0..spp {
                let root = Sampler::<T>::new(x, y, 0, i);
                for k in 0..dims / 4 {
                    let v = black_box(root.new_domain(k)).draw_sample::<4>();
                    sum = sum.wrapping_add(v[0] ^ v[1] ^ v[2] ^ v[3]);
                }
            }
        }
    }
    sum
}

fn time<T: SamplerImpl>(spp: i32, dims: i32, repeats: u32) -> (f64, f64, u32) {
    Sampler::<T>::warm_cache();
    let mut sum = draw_all::<T>(spp, dims); // warm-up
    let mut t = Vec::new();
    for _ in 0..repeats {
        let t0 = cpu_seconds();
        sum = sum.wrapping_add(draw_all::<T>(spp, dims));
        t.push(cpu_seconds() - t0);
    }
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let draws = (TILE * TILE) as f64 * spp as f64 * dims as f64;
    let med = t[t.len() / 2];
    let spread = (t[t.len() - 1] - t[0]) / med;
    (med * 1e9 / draws, spread, sum)
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 5 {
        eprintln!("usage: openqmc_peer sobol|pmj|lattice|sobolbn|pmjbn|latticebn SPP DIMS REPEATS");
        std::process::exit(2);
    }
    let spp: i32 = a[2].parse().expect("SPP");
    let dims: i32 = a[3].parse().expect("DIMS");
    let reps: u32 = a[4].parse().expect("REPEATS");
    let (ns, spread, sum) = match a[1].as_str() {
        "sobol" => time::<<SobolSampler as Wrap>::Imp>(spp, dims, reps),
        "pmj" => time::<<PmjSampler as Wrap>::Imp>(spp, dims, reps),
        "lattice" => time::<<LatticeSampler as Wrap>::Imp>(spp, dims, reps),
        "sobolbn" => time::<<SobolBnSampler as Wrap>::Imp>(spp, dims, reps),
        "pmjbn" => time::<<PmjBnSampler as Wrap>::Imp>(spp, dims, reps),
        "latticebn" => time::<<LatticeBnSampler as Wrap>::Imp>(spp, dims, reps),
        _ => {
            eprintln!("openqmc_peer: unknown sampler {}", a[1]);
            std::process::exit(2);
        }
    };
    println!("{} {:.3} {:.0}%{} {:08x}", a[1], ns, 100.0 * spread, if spread > 0.25 { "!" } else { "" }, sum);
}

/// The implementation type behind a Sampler<T> alias.
trait Wrap {
    type Imp: SamplerImpl;
}
impl<T: SamplerImpl> Wrap for Sampler<T> {
    type Imp = T;
}
