package rayo.render;

import java.util.List;
import java.util.Objects;
import rayo.geometry.CollisionData;
import rayo.geometry.Ray;
import rayo.math.Vector3;
import rayo.scene.PointLight;
import rayo.scene.Scene;

/**
 * Lambert (perfectly diffuse) shading of a hit, with hard shadows and an ambient term. The
 * linear RGB radiance leaving the hit point {@code x} towards the eye is
 * <pre>
 * L = ρ·A  +  ρ/π · Σ_lights I·max(0, n·l)/r² · V(x, p)
 * </pre>
 * with {@code ρ} the object's albedo ({@code SceneObject.color()}), {@code n} the unit normal
 * facing the ray ({@code getFacingNormal()}, so both sides of a surface are lit alike),
 * {@code p} the light's position, {@code r = |p − x|}, {@code l = (p − x)/r}, {@code I} its
 * RGB intensity, and {@code V} the scene's visibility function ({@link Scene#visible}), one
 * shadow ray per light with {@code n·l > 0}. Products of colours are per channel.
 *
 * <p><b>Ambient.</b> {@code ρ·A} is what a uniform sky of radiance {@code A} would give a
 * surface that sees all of it, without its occlusion; it keeps shadows from being pure black.
 * A point in shadow of every light therefore shows exactly {@code ρ·A}.
 *
 * <p><b>No lights.</b> A scene without lights is lit by a headlight: a directional light along
 * each primary ray, of irradiance {@code π} at normal incidence, so that
 * {@code L = ρ·A + ρ·max(0, n·(−d))} with {@code d} the unit ray direction: a surface facing
 * the eye shows its albedo. Being at the eye, it casts no visible shadows and no shadow rays.
 *
 * <p>A light exactly at the hit point ({@code r = 0}) contributes nothing rather than a
 * division by zero. Immutable and thread-safe.
 */
public final class Lambert {

    private final Scene scene;
    private final List<PointLight> lights;
    private final double ambient;

    /**
     * @param ambient the ambient radiance {@code A}, the same in every channel
     * @throws IllegalArgumentException if {@code ambient} is negative or not finite
     */
    public Lambert(Scene scene, double ambient) {
        this.scene = Objects.requireNonNull(scene, "scene");
        if (!(ambient >= 0 && ambient < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("the ambient radiance must be a finite number ≥ 0, not " + ambient);
        }
        this.lights = scene.getLights();
        this.ambient = ambient;
    }

    /**
     * Writes the radiance {@code L} of the class comment at {@code hit}, found along
     * {@code ray}, into {@code rgb[0..2]}.
     *
     * @param hit a hit of the scene ({@code isHit()}, with an object index)
     * @param ray the ray that found it; its direction must be unit (the headlight's cosine)
     * @return the number of shadow rays cast
     */
    public int shade(CollisionData hit, Ray ray, double[] rgb) {
        Vector3 albedo = scene.getObject(hit.getObjectIndex()).color();
        Vector3 x = hit.getPoint();
        Vector3 n = hit.getFacingNormal();
        double r = ambient;
        double g = ambient;
        double b = ambient;
        int shadowRays = 0;
        if (lights.isEmpty()) {
            double cos = Math.max(0, -n.dotProduct(ray.getDirection()));
            r += cos;
            g += cos;
            b += cos;
        }
        for (PointLight light : lights) {
            Vector3 toLight = light.getPosition().subtract(x);
            double r2 = toLight.magnitudeSquared();
            if (!(r2 > 0)) {
                continue;
            }
            double cos = n.dotProduct(toLight) / Math.sqrt(r2);
            if (!(cos > 0)) {
                continue; // behind the surface: no light, and no shadow ray to spend on it
            }
            shadowRays++;
            if (scene.visible(x, light.getPosition())) {
                double k = cos / (Math.PI * r2);
                Vector3 intensity = light.getIntensity();
                r += intensity.x() * k;
                g += intensity.y() * k;
                b += intensity.z() * k;
            }
        }
        rgb[0] = albedo.x() * r;
        rgb[1] = albedo.y() * g;
        rgb[2] = albedo.z() * b;
        return shadowRays;
    }
}
