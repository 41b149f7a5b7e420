"""Algorithm 2's claims (Section 6.3), in the paper's order; verify/claims/registry.py lists all."""

from __future__ import annotations

from verify.claims.claim import ALG2_MODEL, Claim

__all__ = ["ALGORITHM2_CLAIMS"]

_A2 = ("pseudocode", "prose")
#: Algorithm 2's correctness claims are also checked under the intended reading, and under it with
#: the third gap closed (intended-meet-top; docs/algorithm2.md).
_A2_INTENDED = (*_A2, "intended-pseudocode", "intended-prose", "intended-meet-top")

ALGORITHM2_CLAIMS: tuple[Claim, ...] = (
    Claim(
        "lemma-7/progress",
        "Section 6.3, Lemma 7 (2.1)",
        "Go-Lines ensures the guaranteed vertical progress of active robots along the upward direction",
        "every completed cycle of a robot that saw a position above its own line raises it (y strictly grows)",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "lemma-7/bounded",
        "Section 6.3, Lemma 7 (2.1)",
        "it moves at least delta along the 60 degree line, so in each move y-coordinate of r_i's location "
        "increases by at least delta*sqrt(3)/2 units",
        "every completed cycle of a robot that saw a position above its own line raises it by at least "
        "sqrt(3)/2 * min(delta, |d - s|): the non-rigid guarantee, travelled at 60 degrees or steeper "
        "(read literally, 'at least delta*sqrt(3)/2' fails whenever the destination is nearer than delta)",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "lemma-7/go-lines",
        "Section 6.3, proof of Lemma 7 (2.1)",
        "Every active robot located below L1() always moves either along its vertical axis or along the "
        "computed Go-Lines.",
        "every completed cycle of a robot that saw a position above its own line moves it vertically up or "
        "along a 60- or 120-degree line (or not at all)",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "lemma-8",
        "Section 6.3, Lemma 8 (2.2)",
        "Horizontal width HW() of robot positions decreases monotonically, HW(t+1) <= HW(t).",
        "the horizontal width (max x - min x) never increases, after any event",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "lemma-9",
        "Section 6.3, Lemma 9 (2.3)",
        "If the distance between extremal points on L1(t0) is d, then all the robots definitely gather at the "
        "intersection T of both extremal lines, located at Y_new = Y_max(0) + sqrt(3)/2 d.",
        "every fair execution gathers, and at T, the meeting point of the initial extremal lines",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "lemma-9/formula",
        "Section 6.3, Lemma 9 (2.3)",
        "If the distance between extremal points on L1(t0) is d, then all the robots definitely gather at the "
        "intersection T of both extremal lines, located at Y_new = Y_max(0) + sqrt(3)/2 d.",
        "robots that gather do so at the height Y_max(0) + sqrt(3)/2 d, d the distance between the extremal "
        "points (leftmost and rightmost) of the topmost line L1(t0): the formula fixes a height, where on it "
        "is T's (lemma-9); a claim of its own beside lemma-9, since the meeting point of the tightest "
        "extremal lines is at this height only when those lines pass through L1's corners",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "lemma-9/extremal-apex",
        "Section 6.3, proof of Lemma 9 (2.3)",
        "If any extremal robot computes the equilateral triangle with a non-extremal position, then it always "
        "computes the vertex at the extremal line along which it is moving. If it computes the triangle vertex "
        "with extremal robots, then it must be the intersection T of both the extremal lines.",
        "a robot on exactly one extremal line of the initial configuration that computes the equilateral "
        "triangle (Case B(1.2)(ii), the algorithm's only such rule: external on its topmost line, it goes to "
        "the upper apex over itself and the farthest position it sees there): with that position on neither "
        "extremal line, the apex is on the robot's own extremal line; with it on the other extremal line, it "
        "is T",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "no-cross-T",
        "Section 6.3, proofs of Lemmas 8 and 9",
        "The Algorithm is designed in such a way that non-extremal robots never move outside the extremal line. "
        "... The Algorithm guarantees that no robot moves across T.",
        "every robot stays in the closed region below both extremal lines of the initial configuration",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
    Claim(
        "theorem-2",
        "Section 6.3, Theorem 2",
        "In the adversarial (N, K) defected view model (N >= 3), Algorithm 2 solves gathering for asynchronous "
        "robots without multiplicity detection, provided they have agreement on the vertical axis.",
        "every fair execution gathers in finite time (refuted by a valid lasso that never gathers)",
        "golines",
        _A2_INTENDED,
        ALG2_MODEL,
        "search",
    ),
)
