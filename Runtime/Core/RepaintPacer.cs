namespace GPUAnimBaker
{
    /// <summary>Lets a repaint through at most <see cref="PerSecond"/> times a second of a clock in seconds.</summary>
    internal sealed class RepaintPacer
    {
        double last = double.NegativeInfinity;

        public RepaintPacer(double perSecond)
        {
            PerSecond = perSecond > 0.0 ? perSecond : 1.0;
        }

        public double PerSecond { get; }

        public double Interval => 1.0 / PerSecond;

        /// <summary>Whether a repaint is due at <paramref name="now"/>; if so, it counts as done then. A clock that went back is due.</summary>
        public bool Due(double now)
        {
            if (now >= last && now - last < Interval) return false;
            last = now;
            return true;
        }
    }

    /// <summary>
    /// When the Editor repaints the Scene views so baked prefabs animate there: the shaders move with a
    /// global clock, but a Scene view draws only when something asks it to. It repaints at a modest
    /// rate, only while a loaded scene holds a GPU-animated renderer, and never in play mode (the game loop
    /// repaints then). Which renderers the scenes hold is searched again only after the hierarchy changed,
    /// and at most once per <see cref="RescanInterval"/> seconds however often it changes, never every tick.
    /// </summary>
    internal sealed class SceneRepaintPolicy
    {
        public const double DefaultPerSecond = 30.0;
        public const double DefaultRescanInterval = 0.5;

        readonly RepaintPacer pacer;
        bool stale = true;
        double lastScan = double.NegativeInfinity;

        public SceneRepaintPolicy(double perSecond = DefaultPerSecond, double rescanInterval = DefaultRescanInterval)
        {
            pacer = new RepaintPacer(perSecond);
            RescanInterval = rescanInterval > 0.0 ? rescanInterval : 0.0;
        }

        public double RescanInterval { get; }

        /// <summary>What the last search found: a renderer drawn with a GPU animation material.</summary>
        public bool HasAnimated { get; private set; }

        /// <summary>The hierarchy changed (objects or scenes added, removed, loaded): search again.</summary>
        public void HierarchyChanged() => stale = true;

        /// <summary>Whether to search the loaded scenes now (after a change, not in play mode, not too soon after the last search).</summary>
        public bool NeedsScan(double now, bool playing)
        {
            if (!stale || playing) return false;
            return now < lastScan || now - lastScan >= RescanInterval;
        }

        /// <summary>Records a search's result.</summary>
        public void Scanned(double now, bool anyAnimated)
        {
            HasAnimated = anyAnimated;
            stale = false;
            lastScan = now;
        }

        /// <summary>Whether to repaint the Scene views now; if so, it counts as done.</summary>
        public bool ShouldRepaint(double now, bool playing) => !playing && HasAnimated && pacer.Due(now);
    }
}
