using System;

namespace GPUAnimBaker
{
    /// <summary>
    /// Where the preview window puts its two objects and its camera. World axes are Unity's (y up, left-handed);
    /// the camera looks along +z, tilted down by <see cref="Pitch"/> degrees, so screen-right is +x: the left
    /// object has the smaller x. Each object's pivot stands on y = 0 and turns about its own vertical axis.
    /// </summary>
    internal struct PreviewFrame
    {
        /// <summary>Pivot position of the left object (y is 0).</summary>
        public double LeftX, LeftZ;

        /// <summary>Pivot position of the right object (y is 0).</summary>
        public double RightX, RightZ;

        public double CameraX, CameraY, CameraZ;

        /// <summary>The camera's rotation about x, degrees (its Euler angles are (Pitch, 0, 0)).</summary>
        public double Pitch;

        /// <summary>Vertical field of view, degrees.</summary>
        public double FieldOfView;

        public double Near, Far;
    }

    /// <summary>
    /// Places the source and the baked prefab side by side and frames both. Each object is measured once, at
    /// its pivot with no turn (<see cref="Bounds3"/> relative to the pivot), and stands in for the sphere
    /// around those bounds: a sphere stays the same whatever the turn, so turning the objects never
    /// clips them or moves the camera. Both slots get the larger radius of the two, so the pair stays
    /// symmetric even when the baked bounds (every frame of every clip) and the source's (one pose) differ.
    /// The camera stands back just far enough for both spheres to fit the view, times <see cref="Margin"/>.
    /// </summary>
    internal static class PreviewLayout
    {
        /// <summary>Space between the two spheres, as a fraction of the slot radius.</summary>
        public const double Gap = 0.25;

        /// <summary>Extra room around the pair, as a factor on the distance that just fits it.</summary>
        public const double Margin = 1.1;

        public const double DefaultFieldOfView = 30.0;
        public const double DefaultPitch = 15.0;

        /// <summary>The radius used for an object with no renderer (empty bounds) or of no size.</summary>
        public const double MinRadius = 0.01;

        /// <param name="left">The left object's bounds, relative to its pivot, unturned.</param>
        /// <param name="right">The right object's bounds, relative to its pivot, unturned.</param>
        /// <param name="turn">Both objects' turn about their vertical axes, degrees (Unity's yaw: 90 turns +z to +x).</param>
        /// <param name="aspect">The view's width over its height.</param>
        public static PreviewFrame Place(Bounds3 left, Bounds3 right, double turn, double aspect,
            double fieldOfView = DefaultFieldOfView, double pitch = DefaultPitch)
        {
            if (!(aspect > 0.0) || double.IsInfinity(aspect)) aspect = 1.0;
            var radius = Math.Max(Radius(left), Radius(right));
            var half = radius * (1.0 + 0.5 * Gap);
            var frame = new PreviewFrame { Pitch = pitch, FieldOfView = fieldOfView };
            Pivot(left, -half, turn, out frame.LeftX, out frame.LeftZ);
            Pivot(right, half, turn, out frame.RightX, out frame.RightZ);

            // Aim at the middle of the pair's height; each sphere then needs the camera at least so far
            // back that it clears the four side planes of the view (a sphere at depth z, off the axis
            // by a, fits inside a plane at half-angle t when z sin t - a cos t >= radius).
            double leftY = Centre(left, 1), rightY = Centre(right, 1);
            var targetY = 0.5 * (leftY + rightY);
            var p = pitch * Math.PI / 180.0;
            var vertical = 0.5 * fieldOfView * Math.PI / 180.0;
            var horizontal = Math.Atan(Math.Tan(vertical) * aspect);
            var distance = 0.0;
            foreach (var sphere in new[] { new[] { -half, leftY - targetY }, new[] { half, rightY - targetY } })
            {
                double x = sphere[0], up = sphere[1] * Math.Cos(p), ahead = -sphere[1] * Math.Sin(p);
                distance = Math.Max(distance, (radius + Math.Abs(x) * Math.Cos(horizontal)) / Math.Sin(horizontal) - ahead);
                distance = Math.Max(distance, (radius + Math.Abs(up) * Math.Cos(vertical)) / Math.Sin(vertical) - ahead);
            }
            distance *= Margin;
            frame.CameraX = 0.0;
            frame.CameraY = targetY + distance * Math.Sin(p);
            frame.CameraZ = -distance * Math.Cos(p);

            // Clip planes well clear of both spheres (each sphere's depth is its offset along the view plus the distance).
            double nearest = double.PositiveInfinity, farthest = 0.0;
            foreach (var y in new[] { leftY, rightY })
            {
                var depth = distance - (y - targetY) * Math.Sin(p);
                nearest = Math.Min(nearest, depth - radius);
                farthest = Math.Max(farthest, depth + radius);
            }
            frame.Near = 0.5 * nearest;
            frame.Far = farthest + radius;
            return frame;
        }

        /// <summary>The radius of the sphere around <paramref name="bounds"/> (half its diagonal).</summary>
        public static double Radius(Bounds3 bounds)
        {
            if (bounds.IsEmpty) return MinRadius;
            double x = bounds.Size(0), y = bounds.Size(1), z = bounds.Size(2);
            var r = 0.5 * Math.Sqrt(x * x + y * y + z * z);
            return r > MinRadius ? r : MinRadius;
        }

        /// <summary>Where the pivot goes so that the turned bounds' centre lands at (<paramref name="slotX"/>, y, 0).</summary>
        static void Pivot(Bounds3 bounds, double slotX, double turn, out double x, out double z)
        {
            double cx = Centre(bounds, 0), cz = Centre(bounds, 2);
            var t = turn * Math.PI / 180.0;
            // Unity's rotation about +y: (x, z) -> (x cos t + z sin t, -x sin t + z cos t).
            var rx = cx * Math.Cos(t) + cz * Math.Sin(t);
            var rz = -cx * Math.Sin(t) + cz * Math.Cos(t);
            x = slotX - rx;
            z = -rz;
        }

        static double Centre(Bounds3 bounds, int axis) => bounds.IsEmpty ? 0.0 : 0.5 * (bounds.Min(axis) + bounds.Max(axis));
    }
}
