"""Small-scale fading on the HAPs–user link: Rician power gain, its ergodic and outage rates (the paper's future work).

The paper's channel is free-space LoS (l. 383–385) and names "small-scale fading, such as Rician fading for
LoS-dominant air-to-ground channels" (l. 409) and "time-varying channel uncertainties" (l. 435) as what it leaves
out. Here the channel power gain of each slot is the design's LoS gain times a unit-mean Rician power |h|² with
factor K (the LoS power over the scattered power): |h|² = X / (2 (K + 1)) with X noncentral χ² of 2 degrees of
freedom and noncentrality 2K (K = 0: Rayleigh, |h|² exponential; K → ∞: no fading). With ψ the slot's LoS SNR,
the rate is B log2(1 + ψ |h|²):

* the **ergodic** rate E[B log2(1 + ψ |h|²)] (a codeword spanning many coherence times: at 10 GHz and a HAPs at
  30 m/s the coherence time is about a millisecond, far below a slot), a one-dimensional integral
  (:func:`ergodic_rate_bps`), in closed form for Rayleigh fading (:func:`rayleigh_ergodic_rate_bps`);
* the **ε-outage** rate B log2(1 + ψ F⁻¹(ε)) with F the CDF of |h|² (a codeword within one coherence time: the
  rate it delivers with probability 1 − ε), in closed form through the χ² quantile (:func:`outage_rate_bps`).

The factor K follows the elevation (:func:`rician_k_factor`: K in dB linear in the elevation angle between a value
at the horizon and one at zenith, the exponential model K(θ) = A1 exp(A2 θ) of You & Zhang, arXiv:1901.04106,
with end values the study assumes, :class:`reproisar.studies.channel.fading_settings.FadingSettings`). One vectorized
function
per equation, SI units in the names (K in linear units unless the name says dB).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate, special, stats

from .docstrings import fill
from .physics import achievable_rate


def rician_k_factor(elevation_rad, k_horizon_db, k_zenith_db):
    """Rician factor K(θ) = A1 exp(A2 θ) with A1 = K(0) and A2 = (2/π) ln(K(π/2)/K(0)): K in dB linear in θ.

    Parameters
    ----------
    elevation_rad : float or array
        Elevation θ of the HAPs seen from the user, in [0, π/2] [rad].
    k_horizon_db : float
        K at the horizon [dB].
    k_zenith_db : float
        K at zenith [dB].

    Returns
    -------
    numpy.ndarray
        K [1].
    """
    el = np.asarray(elevation_rad, dtype=float)
    if np.any(~np.isfinite(el)) or np.any(el < 0) or np.any(el > math.pi / 2 + 1e-12):
        raise ValueError(f"elevation_rad must lie in [0, pi/2]; got {el!r}")
    k_db = k_horizon_db + (k_zenith_db - k_horizon_db) * el / (math.pi / 2)
    return 10.0 ** (k_db / 10.0)


def _check_k(k):
    k = np.asarray(k, dtype=float)
    if np.any(~np.isfinite(k)) or np.any(k < 0):
        raise ValueError(f"the Rician factor K must be finite and >= 0; got {k!r}")
    return k


def _power(k):
    """The unit-mean Rician power |h|² = X / (2 (K + 1)), X noncentral χ²(2, 2K), as a frozen distribution (K = 0:
    χ²(2), |h|² exponential)."""
    k = _check_k(k)
    return stats.ncx2(2, 2.0 * k, scale=1.0 / (2.0 * (k + 1.0)))


#: the entries of the Rician power's distribution functions (:mod:`reproisar.core.docstrings`)
_DOC = {
    "power_gain": """\
Parameters
----------
x : float or array
    Power gain x ≥ 0 [1].
k : float or array
    Rician factor K ≥ 0 [1].

Returns
-------
numpy.ndarray
""",
}


@fill(_DOC)
def rician_power_cdf(x, k):
    """CDF of the unit-mean Rician power |h|²: F(x) = P[X ≤ 2 (K + 1) x], X noncentral χ²(2, 2K).

    %(power_gain)s
        F(x) [1].
    """
    return _power(k).cdf(np.asarray(x, dtype=float))


@fill(_DOC)
def rician_power_sf(x, k):
    """Survival function 1 − F(x) of the unit-mean Rician power |h|² (:func:`rician_power_cdf`), computed directly
    (no cancellation in the tail).

    %(power_gain)s
        1 − F(x) [1].
    """
    return _power(k).sf(np.asarray(x, dtype=float))


def rician_power_quantile(p, k):
    """Quantile F⁻¹(p) of the unit-mean Rician power |h|² (:func:`rician_power_cdf`).

    Parameters
    ----------
    p : float or array
        Probability in (0, 1) [1].
    k : float or array
        Rician factor K ≥ 0 [1].

    Returns
    -------
    numpy.ndarray
        The power gain x with F(x) = p [1].
    """
    p = np.asarray(p, dtype=float)
    if np.any(~(p > 0)) or np.any(~(p < 1)):
        raise ValueError(f"the probability p must lie in (0, 1); got {p!r}")
    return _power(k).ppf(p)


def rayleigh_ergodic_rate_bps(snr, bandwidth_hz):
    """Ergodic rate under Rayleigh fading (K = 0), B e^(1/ψ) E1(1/ψ) / ln 2 (|h|² exponential of unit mean).

    Parameters
    ----------
    snr : float or array
        The LoS SNR ψ > 0 [1].
    bandwidth_hz : float
        Bandwidth B [Hz].

    Returns
    -------
    numpy.ndarray
        The ergodic rate [bit/s].
    """
    x = 1.0 / np.asarray(snr, dtype=float)
    # e^x E1(x); where e^x would overflow (x > 700, ψ below 1/700) its asymptotic series 1/x (1 − 1/x + 2/x² − 6/x³),
    # whose next term is below 24/x⁵ < 1e-13 of it there
    small = np.minimum(x, 700.0)
    near = np.exp(small) * special.exp1(small)
    far = (1.0 - 1.0 / x + 2.0 / x**2 - 6.0 / x**3) / x
    return bandwidth_hz * np.where(x <= 700.0, near, far) / math.log(2.0)


def ergodic_rate_bps(snr, k, bandwidth_hz):
    """Ergodic rate E[B log2(1 + ψ |h|²)] under Rician fading of factor K, slot by slot, by the one-dimensional
    integral B / ln 2 ∫₀^∞ (1 − F(x)) ψ / (1 + ψ x) dx (integration by parts), every slot at once by adaptive
    vector quadrature to 1e-10 relative.

    Parameters
    ----------
    snr : float or array
        The LoS SNR ψ ≥ 0 of each slot [1].
    k : float or array
        Rician factor K ≥ 0 of each slot (broadcast against ``snr``) [1].
    bandwidth_hz : float
        Bandwidth B [Hz].

    Returns
    -------
    numpy.ndarray
        The ergodic rate of each slot [bit/s].
    """
    s, kk = np.broadcast_arrays(np.asarray(snr, dtype=float), _check_k(k))
    s, kk = s.ravel(), kk.ravel()
    if np.any(~np.isfinite(s)) or np.any(s < 0):
        raise ValueError(f"the SNR must be finite and >= 0; got {snr!r}")
    if s.size == 0:
        return np.zeros(np.shape(snr))

    power = _power(kk)  # frozen once: the integrand is evaluated hundreds of times

    def integrand(x):
        return power.sf(x) * s / (1.0 + s * x)

    # |h|²'s tail decays like exp(−(K + 1) x) beyond its mean 1: past 1 + 60 / (K + 1) standard widths it is below
    # e^-50 of the integrand
    upper = float(np.max(1.0 + 60.0 / (kk + 1.0) + 60.0 * np.sqrt(2.0 * kk + 1.0) / (kk + 1.0)))
    val, _ = integrate.quad_vec(integrand, 0.0, upper, epsrel=1e-10, epsabs=0.0, limit=400)
    return (bandwidth_hz * val / math.log(2.0)).reshape(np.broadcast(np.asarray(snr), np.asarray(k)).shape)


def outage_rate_bps(snr, k, outage_probability, bandwidth_hz):
    """ε-outage rate B log2(1 + ψ F⁻¹(ε)): the rate a codeword within one coherence time delivers with probability
    1 − ε.

    Parameters
    ----------
    snr : float or array
        The LoS SNR ψ ≥ 0 of each slot [1].
    k : float or array
        Rician factor K ≥ 0 [1].
    outage_probability : float
        ε in (0, 1) [1].
    bandwidth_hz : float
        Bandwidth B [Hz].

    Returns
    -------
    numpy.ndarray
        The ε-outage rate of each slot [bit/s].
    """
    fade = rician_power_quantile(outage_probability, k)
    return achievable_rate(np.asarray(snr, dtype=float) * fade, bandwidth_hz)


def rician_power_samples(k, size, rng: np.random.Generator):
    """Draws of the unit-mean Rician power |h|² = |√(K/(K+1)) + √(1/(K+1)) w|², w circular complex Gaussian of unit
    variance.

    Parameters
    ----------
    k : float or array
        Rician factor K ≥ 0 (broadcast against ``size``) [1].
    size : tuple of int
        The shape of the draws [-].
    rng : numpy.random.Generator
        The seeded generator [-].

    Returns
    -------
    numpy.ndarray
        |h|² [1].
    """
    k = _check_k(k)
    w = (rng.standard_normal(size) + 1j * rng.standard_normal(size)) / math.sqrt(2.0)
    h = np.sqrt(k / (k + 1.0)) + np.sqrt(1.0 / (k + 1.0)) * w
    return np.abs(h) ** 2
