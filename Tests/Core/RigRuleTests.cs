using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class RigRuleTests
    {
        const string Fox = "Assets/Models/Fox.fbx";

        static RigFacts Model(string animationType) => new RigFacts { AssetPath = Fox, AnimationType = animationType };

        static RigFacts Human() => new RigFacts
        {
            AssetPath = "Assets/Characters/Knight.fbx", AnimationType = "Human", HasAnimator = true, HasAvatar = true, AvatarIsValid = true, AvatarIsHuman = true
        };

        [Test]
        public void KindOf_MapsUnitysAnimationTypeNames()
        {
            Assert.AreEqual(RigKind.Legacy, RigRule.KindOf(Fox, "Legacy"));
            Assert.AreEqual(RigKind.Generic, RigRule.KindOf(Fox, "Generic"));
            Assert.AreEqual(RigKind.Humanoid, RigRule.KindOf(Fox, "Human"));
            // The inspector's label is not the enum's name.
            Assert.Throws<BakeException>(() => RigRule.KindOf(Fox, "Humanoid"));
        }

        [Test]
        public void DefaultSampler_IsOnePerRig()
        {
            Assert.AreEqual(SamplerKind.AnimationSample, RigRule.DefaultSampler(RigKind.Legacy));
            Assert.AreEqual(SamplerKind.SampleAnimation, RigRule.DefaultSampler(RigKind.Generic));
            Assert.AreEqual(SamplerKind.Playables, RigRule.DefaultSampler(RigKind.Humanoid));
        }

        [Test]
        public void Legacy_WithAnimation_SamplesWithAnimationSampleAndNeedsNoRule()
        {
            var facts = Model("Legacy");
            facts.HasAnimation = true;
            var choice = RigRule.Choose(facts);
            Assert.AreEqual(RigKind.Legacy, choice.Rig);
            Assert.AreEqual(SamplerKind.AnimationSample, choice.Sampler);
            Assert.IsFalse(choice.NeedsLegacyRule);
            StringAssert.Contains("Animation.Sample", choice.Reason);
        }

        [Test]
        public void Legacy_WithoutAnimation_IsTheOnlyCaseThatNeedsTheLegacyRule()
        {
            var choice = RigRule.Choose(Model("Legacy"));
            Assert.AreEqual(SamplerKind.AnimationSample, choice.Sampler);
            Assert.IsTrue(choice.NeedsLegacyRule);
            StringAssert.Contains("Normalize import settings", choice.Reason);
        }

        [Test]
        public void Generic_SamplesWithSampleAnimation_WithOrWithoutAnAvatar()
        {
            var facts = Model("Generic");
            var choice = RigRule.Choose(facts);
            Assert.AreEqual(RigKind.Generic, choice.Rig);
            Assert.AreEqual(SamplerKind.SampleAnimation, choice.Sampler);
            Assert.IsFalse(choice.NeedsLegacyRule);
            facts.HasAnimator = facts.HasAvatar = facts.AvatarIsValid = true;
            Assert.AreEqual(SamplerKind.SampleAnimation, RigRule.Choose(facts).Sampler);
        }

        [Test]
        public void Generic_OptimizedGameObjects_GoesThroughTheAnimator()
        {
            var facts = Model("Generic");
            facts.OptimizeGameObjects = true;
            facts.HasAnimator = facts.HasAvatar = facts.AvatarIsValid = true;
            var choice = RigRule.Choose(facts);
            Assert.AreEqual(RigKind.Generic, choice.Rig);
            Assert.AreEqual(SamplerKind.Playables, choice.Sampler);
            Assert.IsFalse(choice.NeedsLegacyRule);
        }

        [Test]
        public void Generic_OptimizedWithoutAValidAvatar_IsRefusedWithTheRigTabFix()
        {
            var facts = Model("Generic");
            facts.OptimizeGameObjects = true;
            facts.HasAvatar = true;
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(facts));
            Assert.AreEqual(Fox, e.Subject);
            StringAssert.Contains("no valid Avatar", e.Message);
            StringAssert.Contains("turn Optimize Game Objects off", e.Message);
        }

        [Test]
        public void Humanoid_WithAValidHumanAvatar_UsesPlayables()
        {
            var choice = RigRule.Choose(Human());
            Assert.AreEqual(RigKind.Humanoid, choice.Rig);
            Assert.AreEqual(SamplerKind.Playables, choice.Sampler);
            Assert.IsFalse(choice.NeedsLegacyRule);
            StringAssert.Contains("Avatar", choice.Reason);
        }

        [Test]
        public void Humanoid_WithoutAnAnimatorComponent_StillUsesPlayables()
        {
            // The glue puts an Animator with the model's Avatar on the hidden instance.
            var facts = Human();
            facts.HasAnimator = false;
            Assert.AreEqual(SamplerKind.Playables, RigRule.Choose(facts).Sampler);
        }

        [Test]
        public void Humanoid_OptimizedGameObjects_StillUsesPlayables()
        {
            var facts = Human();
            facts.OptimizeGameObjects = true;
            Assert.AreEqual(SamplerKind.Playables, RigRule.Choose(facts).Sampler);
        }

        [Test]
        public void Humanoid_InvalidAvatar_NamesTheModelAndTheRigTab()
        {
            var facts = Human();
            facts.AvatarIsValid = false;
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(facts));
            Assert.AreEqual("Assets/Characters/Knight.fbx", e.Subject);
            StringAssert.Contains("Avatar is not valid", e.Message);
            StringAssert.Contains("Rig tab click Configure", e.Message);
            StringAssert.DoesNotContain("Normalize", e.Message);
        }

        [Test]
        public void Humanoid_NoAvatar_SaysCreateFromThisModel()
        {
            var facts = Human();
            facts.HasAvatar = facts.AvatarIsValid = facts.AvatarIsHuman = false;
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(facts));
            Assert.AreEqual("Assets/Characters/Knight.fbx", e.Subject);
            StringAssert.Contains("has no Avatar", e.Message);
            StringAssert.Contains("Avatar Definition to Create From This Model", e.Message);
        }

        [Test]
        public void Humanoid_GenericAvatar_IsRefused()
        {
            var facts = Human();
            facts.AvatarIsHuman = false;
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(facts));
            StringAssert.Contains("not a human one", e.Message);
        }

        [Test]
        public void None_IsRefusedWithTheAnimationTypeToSet()
        {
            var facts = Model("None");
            facts.HasAnimation = true;
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(facts));
            Assert.AreEqual(Fox, e.Subject);
            StringAssert.Contains("Animation Type is None", e.Message);
            StringAssert.Contains("set Animation Type to Generic", e.Message);
        }

        [Test]
        public void UnknownAnimationType_IsRefusedNamingIt()
        {
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(Model("Mecanim")));
            Assert.AreEqual(Fox, e.Subject);
            StringAssert.Contains("'Mecanim'", e.Message);
        }

        [Test]
        public void NoImporter_AnimationComponentAlone_IsLegacy()
        {
            var facts = Model("");
            facts.HasAnimation = true;
            var choice = RigRule.Choose(facts);
            Assert.AreEqual(RigKind.Legacy, choice.Rig);
            Assert.AreEqual(SamplerKind.AnimationSample, choice.Sampler);
            Assert.IsFalse(choice.NeedsLegacyRule, "a prefab has no importer to change");
        }

        [Test]
        public void NoImporter_HumanAvatar_IsHumanoid_AndAnInvalidOneIsRefused()
        {
            var facts = Human();
            facts.AnimationType = null;
            facts.HasAnimation = true;
            var choice = RigRule.Choose(facts);
            Assert.AreEqual(RigKind.Humanoid, choice.Rig);
            Assert.AreEqual(SamplerKind.Playables, choice.Sampler);
            facts.AvatarIsValid = false;
            StringAssert.Contains("Avatar is not valid", Assert.Throws<BakeException>(() => RigRule.Choose(facts)).Message);
        }

        [Test]
        public void NoImporter_OtherwiseGeneric_AndOptimizedNeedsAnAnimatorWithAValidAvatar()
        {
            var facts = Model("");
            facts.HasAnimator = true;
            Assert.AreEqual(SamplerKind.SampleAnimation, RigRule.Choose(facts).Sampler);
            Assert.AreEqual(RigKind.Generic, RigRule.Choose(facts).Rig);
            facts.OptimizeGameObjects = true;
            var e = Assert.Throws<BakeException>(() => RigRule.Choose(facts));
            StringAssert.Contains("Turn Optimize Game Objects off", e.Message);
            facts.HasAvatar = facts.AvatarIsValid = true;
            Assert.AreEqual(SamplerKind.Playables, RigRule.Choose(facts).Sampler);
        }
    }
}
