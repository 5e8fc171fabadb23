using System;
using GPUAnimBaker.Internal;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>
    /// Plays a baked GPU animation: fade-in, loop, End(), fade-out, stopped. The shader computes
    /// time and alpha; this component writes its renderers' MaterialPropertyBlock only when the
    /// state changes (play, end, a clip switch, a speed or time-scale change), never per frame,
    /// and instances of one material still batch with GPU instancing.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("GPU Anim Baker/GPU Anim Player")]
    public sealed partial class GPUAnimPlayer : MonoBehaviour
    {
        PlayerStateMachine machine;
        Renderer[] renderers;
        MaterialPropertyBlock block;
        int written = -1;
        int writtenMap = -1;

        /// <summary>Raised once faded out (after End) or stopped.</summary>
        public event Action<GPUAnimPlayer> Stopped;

        public PlayerState State => machine == null ? PlayerState.Stopped : machine.State;

        public bool IsPlaying => State != PlayerState.Stopped;

        /// <summary>Seconds into the current clip's play time (before looping), as the shader sees it.</summary>
        public float PlayTime => machine == null ? 0f : (float)machine.PlayTimeAt(Now);

        /// <summary>Shader time: Unity's <c>_Time.y</c> is the scaled time since the level loaded.</summary>
        static double Now => Time.timeSinceLevelLoad;

        /// <summary>Plays <paramref name="clipName"/> (null: the clip set in the inspector), fading in.</summary>
        public void Play(string clipName = null)
        {
            var index = ClipIndex(clipName ?? clip);
            var offset = randomStartOffset > 0f ? UnityEngine.Random.Range(0f, randomStartOffset) : 0f;
            Command(m => m.Play(Now, data.Clips[index].ToPlayerClip(), offset));
        }

        /// <summary>Switches to <paramref name="clipName"/>, blending the pose (clips of one map set; otherwise a cut).</summary>
        public void CrossFade(string clipName, float duration = -1f)
        {
            var index = ClipIndex(clipName);
            Command(m => m.CrossFade(Now, data.Clips[index].ToPlayerClip(), duration < 0f ? crossFade : duration));
        }

        /// <summary>The end command: fade out, then stop.</summary>
        public void End() => Command(m => m.End(Now));

        /// <summary>Stops at once, with no fade-out.</summary>
        public void Stop()
        {
            if (machine == null || machine.State == PlayerState.Stopped) return;
            Command(m => m.Stop(Now));
            OnFadedOut();
        }

        public void Pause() => Command(m => m.Pause(Now));

        public void Resume() => Command(m => m.Resume(Now));

        void OnEnable()
        {
            if (playOnEnable && data != null && data.Clips.Length > 0) Play();
        }

        void OnDisable()
        {
            GPUAnimPlayerRunner.Forget(this);
            if (machine != null && machine.State != PlayerState.Stopped) machine.Stop(Now);
        }

        /// <summary>Runs a command on the state machine, then writes and schedules what changed.</summary>
        void Command(Action<PlayerStateMachine> command)
        {
            if (machine == null)
            {
                if (data == null) throw new InvalidOperationException($"{name}: GPUAnimPlayer has no GPUAnimData; assign the baked data asset.");
                machine = new PlayerStateMachine(new PlayerOptions { Speed = speed, FadeIn = fadeIn, FadeOut = fadeOut, UnscaledTime = unscaledTime });
            }
            if (unscaledTime) machine.SetTimeScale(Now, Time.timeScale);
            command(machine);
            GPUAnimPlayerRunner.Register(this);
            Flush();
        }

        /// <summary>Writes the properties if they changed and asks to be woken at the next event.</summary>
        internal void Flush()
        {
            if (machine.Version != written)
            {
                Write(machine.Properties, machine.Clip.Map);
                written = machine.Version;
            }
            GPUAnimPlayerRunner.Schedule(this, machine.NextEventTime, unscaledTime);
        }

        /// <summary>Called by the runner when the next event is due.</summary>
        internal void Wake(double now)
        {
            if (machine == null) return;
            if (machine.Update(now) == PlayerEvent.Stopped) OnFadedOut();
            else Flush();
        }

        /// <summary>Called by the runner when a scene load restarted the shader's clock.</summary>
        internal void ShiftTime(double delta)
        {
            if (machine == null) return;
            machine.ShiftTime(delta);
            Flush();
        }

        /// <summary>Called by the runner when the time scale changed (unscaled-time players only).</summary>
        internal void TimeScaleChanged(float scale)
        {
            if (machine != null && machine.SetTimeScale(Now, scale)) Flush();
        }

        void OnFadedOut()
        {
            GPUAnimPlayerRunner.Forget(this);
            Stopped?.Invoke(this);
            stopped.Invoke();
            switch (stopAction)
            {
                case StopAction.Deactivate:
                    gameObject.SetActive(false);
                    break;
                case StopAction.Destroy:
                    Destroy(gameObject);
                    break;
            }
        }

        void Write(PlaybackProperties p, int map)
        {
            if (renderers == null) renderers = GetComponentsInChildren<Renderer>(true);
            if (block == null) block = new MaterialPropertyBlock();
            foreach (var renderer in renderers)
            {
                renderer.GetPropertyBlock(block);
                GPUAnimPropertyIds.Write(block, p);
                // Per-clip layout: each clip has its own maps.
                if (map != writtenMap && map < data.Maps.Length) GPUAnimPropertyIds.WriteMaps(block, data.Maps[map]);
                renderer.SetPropertyBlock(block);
            }
            writtenMap = map;
        }

        int ClipIndex(string clipName)
        {
            if (data == null) throw new InvalidOperationException($"{name}: GPUAnimPlayer has no GPUAnimData; assign the baked data asset.");
            if (data.Clips.Length == 0) throw new InvalidOperationException($"{name}: {data.name} has no clips; bake at least one clip.");
            if (string.IsNullOrEmpty(clipName)) return 0;
            var index = data.IndexOf(clipName);
            if (index < 0) throw new ArgumentException($"{name}: {data.name} has no clip '{clipName}'.", nameof(clipName));
            return index;
        }
    }
}
