package rayo.bench;

import static rayo.bench.BenchData.N;

import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import rayo.geometry.CollisionData;
import rayo.geometry.Primitive;
import rayo.geometry.Ray;
import rayo.math.Transform;

/**
 * Rays per second for every rayo primitive: {@code hitDistance} (only {@code t}, allocation
 * free) and {@code checkCollision} (the full {@link CollisionData}: point, normal, tangent,
 * UV), on a mostly-hitting and a mostly-missing set of N = 1024 rays ({@link RaySets}), with
 * the primitive at the identity and placed by a rotation + non-uniform scale + translation
 * ({@link Scenes#TRS}), which adds the world-to-local step.
 *
 * <p>One operation is one ray: each invocation walks all N rays and
 * {@code @OperationsPerInvocation(N)} divides, so the score is ns per ray (1000 / score = M
 * rays/s). Results are summed and returned: {@code t} of each hit, and for
 * {@code checkCollision} also the point, normal, tangent and UV, so none of them is dead
 * code. Each {@code shape} runs in its own forked JVM, so the {@code primitive.hitDistance}
 * call site sees one class: the numbers are the monomorphic best case, as inside a mesh or
 * a BVH leaf of one kind, not a megamorphic scene loop.
 *
 * <p>An {@code aabb} has no transform of its own; its {@code trs} row is the world bounds
 * of the box placed by {@link Scenes#TRS}, the same kernel on other numbers.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(1)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class IntersectionBenchmark {

    @Param({"plane", "sphere", "disc", "rectangle", "cylinder", "triangle", "box", "aabb", "mesh", "group"})
    String shape;

    @Param({"identity", "trs"})
    String placement;

    @Param({"hit", "miss"})
    String rays;

    Primitive primitive;
    Ray[] set;

    @Setup
    public void setup() {
        primitive = Scenes.shape(shape, placement.equals("identity") ? Transform.identity() : Scenes.TRS);
        boolean hits = rays.equals("hit");
        set = RaySets.of(primitive, Scenes.aimOf(primitive), Scenes.placementOf(primitive), hits,
                0x5EED_0300L + shape.hashCode());
        int expected = hits ? RaySets.MAJORITY : RaySets.MINORITY;
        if (RaySets.countHits(primitive, set) != expected) {
            throw new IllegalStateException(shape + "/" + placement + "/" + rays + ": wrong hit count");
        }
        for (Ray r : set) { // the two queries agree on every ray
            double t = primitive.hitDistance(r);
            CollisionData c = primitive.checkCollision(r);
            if (c.isHit() != (t != Double.POSITIVE_INFINITY) || (c.isHit() && c.getT() != t)) {
                throw new IllegalStateException(shape + ": hitDistance " + t + " but checkCollision " + c + " for " + r);
            }
        }
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double hitDistance() {
        Primitive p = primitive;
        double sum = 0;
        for (Ray r : set) {
            double t = p.hitDistance(r);
            if (t != Double.POSITIVE_INFINITY) {
                sum += t;
            }
        }
        return sum;
    }

    @Benchmark
    @OperationsPerInvocation(N)
    public double checkCollision() {
        Primitive p = primitive;
        double sum = 0;
        for (Ray r : set) {
            CollisionData c = p.checkCollision(r);
            if (c.isHit()) {
                sum += c.getT() + c.getPoint().x() + c.getNormal().y() + c.getTangent().z() + c.getU() + c.getV();
            }
        }
        return sum;
    }
}
