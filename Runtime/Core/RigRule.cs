namespace GPUAnimBaker
{
    /// <summary>
    /// The rig a model is baked as. Named after the Rig tab's Animation Type as the inspector shows it
    /// (ModelImporterAnimationType Legacy = 1, Generic = 2, Human = 3, shown "Humanoid").
    /// </summary>
    internal enum RigKind
    {
        Legacy,
        Generic,
        Humanoid
    }

    /// <summary>How the bake poses the model at each frame's time.</summary>
    internal enum SamplerKind
    {
        /// <summary>Legacy: the model's Animation component, its state set to the time, then Animation.Sample (the seed's way).</summary>
        AnimationSample,
        /// <summary>Generic: AnimationClip.SampleAnimation on a hidden instance; moves the bone transforms by their paths.</summary>
        SampleAnimation,
        /// <summary>
        /// Humanoid, and Generic with optimized game objects: a PlayableGraph of an AnimationClipPlayable and an
        /// AnimationPlayableOutput on an Animator that has the model's Avatar, set to the time and evaluated.
        /// </summary>
        Playables
    }

    /// <summary>What the sampler choice reads of a model, from its ModelImporter and its prefab's components.</summary>
    internal sealed class RigFacts
    {
        /// <summary>Project path of the model or prefab, for messages.</summary>
        public string AssetPath = "";

        /// <summary>
        /// The importer's ModelImporterAnimationType by name (<c>None</c>, <c>Legacy</c>, <c>Generic</c>, <c>Human</c>),
        /// or empty when the asset has no ModelImporter (a prefab made in the project): its components decide then.
        /// </summary>
        public string AnimationType = "";

        /// <summary>The model has an Animation component (Legacy).</summary>
        public bool HasAnimation;

        /// <summary>The model has an Animator component.</summary>
        public bool HasAnimator;

        /// <summary>The model has an Avatar: the Animator's, or else the importer's.</summary>
        public bool HasAvatar;

        /// <summary>Avatar.isValid.</summary>
        public bool AvatarIsValid;

        /// <summary>Avatar.isHuman.</summary>
        public bool AvatarIsHuman;

        /// <summary>Rig tab, Optimize Game Objects: the bones are not transforms, only the Animator can pose the skin.</summary>
        public bool OptimizeGameObjects;
    }

    /// <summary>The sampler a model is baked with, and whether the Legacy import rule is what it needs.</summary>
    internal sealed class RigChoice
    {
        public RigKind Rig;
        public SamplerKind Sampler;

        /// <summary>
        /// The model can only be baked after the Legacy import rule ('Normalize import settings') has run:
        /// it is imported as Legacy but has no Animation component to sample with. Nowhere else is the
        /// rule offered, since every other model bakes through its Animator or SampleAnimation as it is.
        /// </summary>
        public bool NeedsLegacyRule;

        /// <summary>Why this sampler, in one line, for the window and the log.</summary>
        public string Reason = "";
    }

    /// <summary>
    /// Chooses the sampler from the model's facts:
    /// <list type="bullet">
    /// <item>Animation Type Legacy: Animation.Sample. Without an Animation component (Import Animation off) the
    /// Legacy rule is needed: it is then the only way, as Animation.Sample is the only sampler of Legacy clips.</item>
    /// <item>Generic: AnimationClip.SampleAnimation on a hidden instance, which needs no Avatar. With Optimize Game
    /// Objects on the bones are no transforms, so the Animator poses the skin: Playables, which need a valid Avatar;
    /// without one the model is refused (turn Optimize Game Objects off).</item>
    /// <item>Human (Humanoid): Playables on an Animator with the model's Avatar, which must be valid and human;
    /// else refused, naming the Rig tab. The Legacy rule is never offered: it would break the Avatar,
    /// its AnimatorControllers and every retargeted clip.</item>
    /// <item>None: refused; set Animation Type to Generic or Humanoid.</item>
    /// <item>No ModelImporter (a prefab): an Animation component without an Animator means Legacy; an Animator
    /// with a human Avatar means Humanoid; anything else Generic.</item>
    /// </list>
    /// </summary>
    internal static class RigRule
    {
        /// <summary>The rig of a ModelImporterAnimationType name; throws for None and for names Unity does not have.</summary>
        public static RigKind KindOf(string assetPath, string animationType)
        {
            switch (animationType)
            {
                case "Legacy": return RigKind.Legacy;
                case "Generic": return RigKind.Generic;
                case "Human": return RigKind.Humanoid;
                case "None":
                    throw new BakeException(assetPath,
                        "Animation Type is None, so the model has no rig to animate. In its Rig tab set Animation Type to Generic " +
                        "(Humanoid for a human character), click Apply and bake again");
                default:
                    throw new BakeException(assetPath,
                        $"Animation Type '{animationType}' is none of None, Legacy, Generic, Humanoid; re-import the model and bake again");
            }
        }

        /// <summary>The sampler each rig uses when nothing else forces one (see <see cref="Choose"/>).</summary>
        public static SamplerKind DefaultSampler(RigKind rig)
        {
            switch (rig)
            {
                case RigKind.Legacy: return SamplerKind.AnimationSample;
                case RigKind.Generic: return SamplerKind.SampleAnimation;
                default: return SamplerKind.Playables;
            }
        }

        /// <summary>The sampler of the model; throws <see cref="BakeException"/> naming the model and the fix when none can bake it.</summary>
        public static RigChoice Choose(RigFacts model)
        {
            var asset = model.AssetPath;
            if (string.IsNullOrEmpty(model.AnimationType)) return ChooseWithoutImporter(model);
            var rig = KindOf(asset, model.AnimationType);
            switch (rig)
            {
                case RigKind.Legacy:
                    if (!model.HasAnimation)
                        return new RigChoice
                        {
                            Rig = rig, Sampler = SamplerKind.AnimationSample, NeedsLegacyRule = true,
                            Reason = "Legacy rig without an Animation component: click 'Normalize import settings' (Import Animation: on) " +
                                     "to sample it with Animation.Sample"
                        };
                    return Make(rig, SamplerKind.AnimationSample, "Legacy rig: sampled with its Animation component (Animation.Sample)");
                case RigKind.Generic:
                    if (!model.OptimizeGameObjects)
                        return Make(rig, SamplerKind.SampleAnimation, "Generic rig: sampled with AnimationClip.SampleAnimation on a hidden copy");
                    if (!model.HasAvatar || !model.AvatarIsValid)
                        throw new BakeException(asset,
                            "is Generic with Optimize Game Objects on, so only its Animator can pose it, and it has no valid Avatar. " +
                            "In its Rig tab turn Optimize Game Objects off (or set Avatar Definition: Create From This Model), click Apply and bake again");
                    return Make(rig, SamplerKind.Playables,
                        "Generic rig with Optimize Game Objects: sampled through its Animator with a PlayableGraph");
                default:
                    RequireHumanAvatar(asset, model);
                    return Make(rig, SamplerKind.Playables, "Humanoid rig: sampled through an Animator with its Avatar (PlayableGraph)");
            }
        }

        static RigChoice ChooseWithoutImporter(RigFacts model)
        {
            if (model.HasAnimation && !model.HasAnimator)
                return Make(RigKind.Legacy, SamplerKind.AnimationSample, "Animation component: sampled with Animation.Sample");
            if (model.HasAvatar && model.AvatarIsHuman)
            {
                RequireHumanAvatar(model.AssetPath, model);
                return Make(RigKind.Humanoid, SamplerKind.Playables, "Animator with a Humanoid Avatar: sampled with a PlayableGraph");
            }
            if (model.OptimizeGameObjects)
            {
                if (!model.HasAnimator || !model.HasAvatar || !model.AvatarIsValid)
                    throw new BakeException(model.AssetPath,
                        "its bones are optimized away, and it has no Animator with a valid Avatar to pose them. " +
                        "Turn Optimize Game Objects off in its model's Rig tab, click Apply and bake again");
                return Make(RigKind.Generic, SamplerKind.Playables, "Generic Animator with optimized bones: sampled with a PlayableGraph");
            }
            return Make(RigKind.Generic, SamplerKind.SampleAnimation, "Generic: sampled with AnimationClip.SampleAnimation on a hidden copy");
        }

        static void RequireHumanAvatar(string asset, RigFacts model)
        {
            if (!model.HasAvatar)
                throw new BakeException(asset,
                    "is Humanoid but has no Avatar. In its Rig tab set Avatar Definition to Create From This Model (or copy " +
                    "another character's Avatar), click Apply and bake again");
            if (!model.AvatarIsValid)
                throw new BakeException(asset,
                    "is Humanoid but its Avatar is not valid, so an Animator cannot pose it. In its Rig tab click Configure, " +
                    "fix the bone mapping the Avatar reports, click Apply and bake again");
            if (!model.AvatarIsHuman)
                throw new BakeException(asset,
                    "is Humanoid but its Avatar is not a human one. In its Rig tab set Avatar Definition to Create From This " +
                    "Model (or pick a Humanoid Avatar), click Apply and bake again");
        }

        static RigChoice Make(RigKind rig, SamplerKind sampler, string reason) =>
            new RigChoice { Rig = rig, Sampler = sampler, Reason = reason };
    }
}
