using System.Collections.Generic;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    /// <summary>
    /// The Play-session lifecycle of the Editor, modelled without Unity: runner objects outlive the
    /// session that made them (HideAndDontSave); a domain reload drops the statics, entering Play mode
    /// without one keeps them; every live runner advances the clock once a frame.
    /// </summary>
    public class RunnerSessionsTests
    {
        sealed class Runner
        {
            public bool Alive = true;
        }

        /// <summary>An Editor: its objects, the runner's static, the clock.</summary>
        sealed class Editor
        {
            public readonly List<Runner> Objects = new List<Runner>();
            public Runner Instance;
            public double Clock;
            readonly bool fixedRunner;

            public Editor(bool fixedRunner)
            {
                this.fixedRunner = fixedRunner;
            }

            public void EnterPlayMode(bool domainReload)
            {
                if (domainReload) Instance = null;
                // RuntimeInitializeLoadType.SubsystemRegistration: the statics are reset.
                if (fixedRunner) RunnerSessions.Start(Objects.FindAll(r => r.Alive), Destroy);
                Instance = null;
                // BeforeSceneLoad: the runner is made.
                Instance = fixedRunner ? RunnerSessions.Ensure(Instance, Create) : Instance ?? Create();
            }

            public void ExitPlayMode()
            {
                // The scene revert destroys scene objects only; a HideAndDontSave host is none.
                if (fixedRunner) RunnerSessions.End(Instance, Destroy);
            }

            public void Frame(double deltaTime)
            {
                foreach (var runner in Objects)
                    if (runner.Alive) Clock += deltaTime;
            }

            Runner Create()
            {
                var runner = new Runner();
                Objects.Add(runner);
                return runner;
            }

            void Destroy(Runner runner)
            {
                runner.Alive = false;
                if (Instance == runner) Instance = null;
            }
        }

        /// <summary>The clock's advance per second of frames in each of three Play sessions.</summary>
        static double[] Speeds(bool fixedRunner, bool[] reloads, bool exitCleanly = true)
        {
            var editor = new Editor(fixedRunner);
            var speeds = new double[reloads.Length];
            for (var s = 0; s < reloads.Length; s++)
            {
                editor.EnterPlayMode(reloads[s]);
                var before = editor.Clock;
                for (var f = 0; f < 60; f++) editor.Frame(1.0 / 60.0);
                speeds[s] = editor.Clock - before;
                if (exitCleanly) editor.ExitPlayMode();
            }
            return speeds;
        }

        [TestCase(true, true, true)]
        [TestCase(false, false, false)]
        [TestCase(true, false, true)]
        [TestCase(false, true, false)]
        public void ThreeSessions_AdvanceTheClockAtOneTimesSpeed(bool first, bool second, bool third)
        {
            var speeds = Speeds(true, new[] { first, second, third });
            foreach (var speed in speeds) Assert.AreEqual(1.0, speed, 1e-9);
        }

        [Test]
        public void ASessionThatDidNotEndCleanly_IsTidiedByTheNext()
        {
            // An Editor crash or a script error can skip the end of a session: the next start still finds and destroys it.
            var speeds = Speeds(true, new[] { true, false, true }, exitCleanly: false);
            foreach (var speed in speeds) Assert.AreEqual(1.0, speed, 1e-9);
        }

        [Test]
        public void TheOldRunner_SpeedsUpEverySession()
        {
            // The runner before this fix: a new host each session, the old ones never destroyed.
            var speeds = Speeds(false, new[] { true, true, true });
            Assert.AreEqual(new[] { 1.0, 2.0, 3.0 }, System.Array.ConvertAll(speeds, s => System.Math.Round(s, 9)));
        }
    }
}
