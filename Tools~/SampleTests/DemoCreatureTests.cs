using System;
using System.Collections.Generic;
using System.Linq;
using GPUAnimBaker.Samples.Demo;
using NUnit.Framework;

// The demo sample's engine-free builder (Samples~/Demo/Editor/DemoCreature.cs, DemoLayout.cs),
// tested under mono. It lives in the sample rather than the package, so these tests live here
// rather than in Tests/ (which Unity compiles without the sample).
namespace GPUAnimBaker.Samples.Demo.Tests
{
    [TestFixture]
    public class DemoCreatureTests
    {
        readonly DemoCreature creature = new DemoCreature();

        static double[] At(double[] xyz, int i) => new[] { xyz[i * 3], xyz[i * 3 + 1], xyz[i * 3 + 2] };
        static double[] At(float[] xyz, int i) => new double[] { xyz[i * 3], xyz[i * 3 + 1], xyz[i * 3 + 2] };
        static double[] Sub(double[] a, double[] b) => new[] { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
        static double Dot(double[] a, double[] b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        static double Length(double[] a) => Math.Sqrt(Dot(a, a));
        static double[] Cross(double[] a, double[] b) => new[] { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };

        static double Largest(double[] a, double[] b)
        {
            var largest = 0.0;
            for (var i = 0; i < a.Length; i++) largest = Math.Max(largest, Math.Abs(a[i] - b[i]));
            return largest;
        }

        [Test]
        public void ArraysHaveOneEntryPerVertex()
        {
            var n = DemoCreature.VertexCount;
            Assert.AreEqual(17 * 13 + 1, n);
            Assert.AreEqual(n * 3, creature.Positions.Length);
            Assert.AreEqual(n * 3, creature.Normals.Length);
            Assert.AreEqual(n * 2, creature.Uvs.Length);
            Assert.AreEqual(n, creature.BoneIndex0.Length);
            Assert.AreEqual(n, creature.Weight1.Length);
            Assert.AreEqual(0, creature.Triangles.Length % 3);
            Assert.AreEqual((16 * 12 * 2 + 12) * 3, creature.Triangles.Length);
        }

        [Test]
        public void TrianglesAreValidAndFaceOutward()
        {
            var t = creature.Triangles;
            for (var i = 0; i < t.Length; i += 3)
            {
                Assert.That(new[] { t[i], t[i + 1], t[i + 2] }, Has.All.InRange(0, DemoCreature.VertexCount - 1));
                Assert.That(t[i] != t[i + 1] && t[i + 1] != t[i + 2] && t[i] != t[i + 2], $"triangle {i / 3} is degenerate");
                var a = At(creature.Positions, t[i]);
                var b = At(creature.Positions, t[i + 1]);
                var c = At(creature.Positions, t[i + 2]);
                // Unity's front face is clockwise seen from the front: in its left-handed space the
                // face normal is cross(b - a, c - a), pointing away from the tube's axis.
                var normal = Cross(Sub(b, a), Sub(c, a));
                Assert.That(Length(normal), Is.GreaterThan(1e-6), $"triangle {i / 3} has no area");
                var centre = new[] { (a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3 };
                var outward = new[] { centre[0], 0.0, centre[2] };
                if (Length(outward) < 0.02) outward = new[] { 0.0, 1.0, 0.0 };
                Assert.That(Dot(normal, outward), Is.GreaterThan(0), $"triangle {i / 3} faces inward");
            }
        }

        [Test]
        public void EveryVertexIsInATriangleAndNormalsAreUnitAndOutward()
        {
            var used = new HashSet<int>(creature.Triangles);
            Assert.AreEqual(DemoCreature.VertexCount, used.Count);
            for (var i = 0; i < DemoCreature.VertexCount; i++)
            {
                var n = At(creature.Normals, i);
                Assert.AreEqual(1.0, Length(n), 1e-5);
                var p = At(creature.Positions, i);
                Assert.That(Dot(n, new[] { p[0], 0.0, p[2] }), Is.GreaterThanOrEqualTo(0));
            }
        }

        [Test]
        public void WeightsSumToOneAndFollowTheNearestBones()
        {
            for (var i = 0; i < DemoCreature.VertexCount; i++)
            {
                Assert.AreEqual(1f, creature.Weight0[i] + creature.Weight1[i], 1e-6f);
                Assert.That(creature.Weight0[i], Is.GreaterThanOrEqualTo(creature.Weight1[i]), "the first weight weighs most, as Unity sorts them");
                Assert.That(creature.BoneIndex0[i], Is.InRange(0, DemoCreature.BoneCount - 1));
                Assert.That(creature.BoneIndex1[i], Is.InRange(0, DemoCreature.BoneCount - 1));
                // The main bone is the one whose rest position is nearest the vertex's height.
                var y = creature.Positions[i * 3 + 1];
                var nearest = Enumerable.Range(0, DemoCreature.BoneCount).OrderBy(b => Math.Abs(creature.RestOrigin(b)[1] - y)).First();
                if (Math.Abs(y / DemoCreature.BoneSpacing % 1 - 0.5) > 1e-4)
                    Assert.AreEqual(nearest, creature.BoneIndex0[i], $"vertex {i} at height {y}");
            }
            Assert.AreEqual(1f, creature.Weight0[0], "the base follows the root bone alone");
            Assert.AreEqual(DemoCreature.BoneCount - 1, creature.BoneIndex0[DemoCreature.VertexCount - 1], "the tip follows the last bone");
        }

        [Test]
        public void BonesFormAChainUpTheTube()
        {
            Assert.AreEqual(new[] { -1, 0, 1, 2 }, creature.BoneParents);
            Assert.AreEqual("Bone0/Bone1/Bone2/Bone3", creature.PathOf(3));
            Assert.AreEqual("Bone0", creature.PathOf(0));
            for (var b = 0; b < DemoCreature.BoneCount; b++)
                Assert.AreEqual(b * 0.5, creature.RestOrigin(b)[1], 1e-6);
        }

        [Test]
        public void TheBaseRestsAtTimeZero()
        {
            // At t = 0 the root bone neither sways nor bobs, so the base ring, bound to it alone, is
            // where the mesh has it; the bones above lag behind and are already out of rest.
            var pose = creature.Pose(0);
            var bind = creature.Positions.Select(v => (double)v).ToArray();
            Assert.That(Largest(pose, bind), Is.GreaterThan(0.01), "bones 1..3 lag, so t = 0 is not the rest pose");
            for (var side = 0; side <= DemoCreature.Sides; side++)
                Assert.That(Largest(At(pose, side), At(bind, side)), Is.LessThan(1e-9));
        }

        [Test]
        public void TheClipLoopsSeamlessly()
        {
            Assert.That(Largest(creature.Pose(0), creature.Pose(DemoCreature.ClipLength)), Is.LessThan(1e-9));
            foreach (var curve in creature.Curves())
            {
                var last = curve.Times.Length - 1;
                Assert.AreEqual(curve.Values[0], curve.Values[last], 1e-9, curve.Path + " " + curve.Property);
                Assert.AreEqual(curve.Slopes[0], curve.Slopes[last], 1e-6, curve.Path + " " + curve.Property);
            }
        }

        [Test]
        public void TheCreatureMovesAndStaysUpright()
        {
            var rest = creature.Pose(0);
            var quarter = creature.Pose(DemoCreature.ClipLength / 4);
            var tip = DemoCreature.VertexCount - 1;
            Assert.That(Length(Sub(At(quarter, tip), At(rest, tip))), Is.GreaterThan(0.3), "the tip sways visibly");
            for (var step = 0; step <= 32; step++)
            {
                var pose = creature.Pose(DemoCreature.ClipLength * step / 32);
                Assert.That(At(pose, tip)[1], Is.GreaterThan(1.5), "the tip stays above the middle of the tube");
                for (var i = 0; i < DemoCreature.VertexCount; i++)
                    Assert.That(pose[i * 3 + 1], Is.GreaterThan(-0.05), "no vertex sinks below the ground");
            }
        }

        [Test]
        public void SkinningPreservesLengthsWithinASingleBone()
        {
            // Two vertices bound to one bone alone keep their distance in every pose: a check of the
            // bone transforms (rotation and translation composed in the right order).
            var creatureBase = Enumerable.Range(0, DemoCreature.Sides + 1).ToArray();
            var bind = creature.Positions.Select(v => (double)v).ToArray();
            var pose = creature.Pose(0.37);
            var before = Length(Sub(At(bind, creatureBase[0]), At(bind, creatureBase[6])));
            var after = Length(Sub(At(pose, creatureBase[0]), At(pose, creatureBase[6])));
            Assert.AreEqual(before, after, 1e-9);
            var tipRing = DemoCreature.Rings * (DemoCreature.Sides + 1);
            Assert.AreEqual(creature.Weight0[tipRing], 1f, "the top ring follows the last bone alone");
            var top = Length(Sub(At(bind, tipRing), At(bind, DemoCreature.VertexCount - 1)));
            Assert.AreEqual(top, Length(Sub(At(pose, tipRing), At(pose, DemoCreature.VertexCount - 1))), 1e-9);
        }

        [Test]
        public void CurvesKeyTheExactMotionWithUnitQuaternions()
        {
            var curves = creature.Curves();
            Assert.AreEqual(DemoCreature.BoneCount * 4 + 3, curves.Count);
            var keys = (int)(DemoCreature.ClipLength * DemoCreature.KeysPerSecond) + 1;
            foreach (var curve in curves)
            {
                Assert.AreEqual(keys, curve.Times.Length);
                Assert.AreEqual(0.0, curve.Times[0]);
                Assert.AreEqual(DemoCreature.ClipLength, curve.Times[keys - 1], 1e-12);
                for (var k = 1; k < keys; k++) Assert.That(curve.Times[k], Is.GreaterThan(curve.Times[k - 1]));
            }
            for (var bone = 0; bone < DemoCreature.BoneCount; bone++)
            {
                var components = curves.Where(c => c.Path == creature.PathOf(bone) && c.Property.StartsWith("localRotation.")).ToList();
                Assert.AreEqual(new[] { "localRotation.x", "localRotation.y", "localRotation.z", "localRotation.w" }, components.Select(c => c.Property).ToArray());
                for (var k = 0; k < keys; k++)
                {
                    var q = components.Select(c => c.Values[k]).ToArray();
                    Assert.AreEqual(1.0, Math.Sqrt(q.Sum(x => x * x)), 1e-9);
                    Assert.That(q[3], Is.GreaterThan(0.9), "small rotations: w stays positive, so Unity needs no continuity fix");
                    Assert.That(q, Is.EqualTo(DemoCreature.Rotation(bone, components[0].Times[k])).Within(1e-12));
                }
            }
            // A slope is the motion's derivative: compare with a coarser difference of the values.
            var sway = curves.First(c => c.Path == creature.PathOf(3) && c.Property == "localRotation.z");
            for (var k = 1; k < keys - 1; k++)
            {
                var estimate = (sway.Values[k + 1] - sway.Values[k - 1]) / (sway.Times[k + 1] - sway.Times[k - 1]);
                Assert.AreEqual(estimate, sway.Slopes[k], 0.02 + 0.02 * Math.Abs(estimate));
            }
            var bob = curves.Where(c => c.Property.StartsWith("localPosition.")).ToList();
            Assert.That(bob.Select(c => c.Path), Is.All.EqualTo("Bone0"), "only the root bone is translated");
            Assert.AreEqual(0.08, bob.Single(c => c.Property == "localPosition.y").Values.Max(), 1e-3);
        }

        [Test]
        public void QuaternionsFollowUnityConventions()
        {
            // Unity: Quaternion.AngleAxis(90, Vector3.up) * Vector3.forward == Vector3.right.
            var q = Quat.AxisAngle(1, Math.PI / 2);
            Assert.That(Quat.Rotate(q, new[] { 0.0, 0.0, 1.0 }), Is.EqualTo(new[] { 1.0, 0.0, 0.0 }).Within(1e-12));
            // a * b rotates by b first: 90 degrees about Y then about Z takes forward to right, then up.
            var z = Quat.AxisAngle(2, Math.PI / 2);
            Assert.That(Quat.Rotate(Quat.Multiply(z, q), new[] { 0.0, 0.0, 1.0 }), Is.EqualTo(new[] { 0.0, 1.0, 0.0 }).Within(1e-12));
        }
    }

    [TestFixture]
    public class DemoLayoutTests
    {
        [Test]
        public void TheSixLooksAreTheSeedsInOrder()
        {
            var recipes = DemoLayout.Recipes();
            Assert.AreEqual(Enum.GetValues(typeof(AnimDisplayMode)).Cast<AnimDisplayMode>().ToArray(), recipes.Select(r => r.DisplayMode).ToArray());
            Assert.AreEqual(6, recipes.Select(r => r.Name).Distinct().Count());
            Assert.AreEqual(AnimBlendMode.Opaque, recipes[0].BlendMode);
            foreach (var r in recipes.Skip(1))
            {
                Assert.AreNotEqual(AnimBlendMode.Opaque, r.BlendMode, r.Name + ": a trail blends, or its faded copies would be cut out");
                Assert.That(r.AnimStep, Is.GreaterThan(0), r.Name + ": copies need a time step to trail");
                Assert.That(1 - (DemoLayout.TrailCopies - 1) * r.FadeStep, Is.GreaterThan(0), r.Name + ": the oldest copy stays visible");
            }
            var drifting = recipes.Where(r => r.DisplayMode == AnimDisplayMode.TrailDrift || r.DisplayMode == AnimDisplayMode.TrailSkipDrift);
            Assert.That(drifting.Select(r => Math.Abs(r.OffsetX) + Math.Abs(r.OffsetY) + Math.Abs(r.OffsetZ)), Is.All.GreaterThan(0));
            Assert.That(recipes.Except(drifting).Select(r => Math.Abs(r.OffsetX) + Math.Abs(r.OffsetY) + Math.Abs(r.OffsetZ)), Is.All.EqualTo(0));
            var skip = recipes.Single(r => r.DisplayMode == AnimDisplayMode.TrailSkip);
            Assert.That(skip.AnimStep, Is.GreaterThan(recipes.Single(r => r.DisplayMode == AnimDisplayMode.Trail).AnimStep), "skipped frames are further apart");
        }

        [Test]
        public void MaxOffsetStepCoversEveryDriftInItsDirection()
        {
            // MeshBuilder grows the bounds by k x offset for copy k, in the offset's direction only:
            // every look's drift must point the same way as the trail offset and be no longer.
            var offset = DemoLayout.MaxOffsetStep();
            foreach (var r in DemoLayout.Recipes())
            {
                var drift = new[] { r.OffsetX, r.OffsetY, r.OffsetZ };
                for (var axis = 0; axis < 3; axis++)
                {
                    Assert.That(drift[axis] * offset[axis], Is.GreaterThanOrEqualTo(0f), r.Name + ": drifts against the trail offset");
                    Assert.That(Math.Abs(drift[axis]), Is.LessThanOrEqualTo(Math.Abs(offset[axis])), r.Name);
                }
            }
            Assert.AreEqual(new[] { -0.3f, 0f, 0f }, offset);
        }

        [Test]
        public void RecipesSitInACentredRow()
        {
            Assert.AreEqual(-5f, DemoLayout.RecipeX(0, 6, 2f));
            Assert.AreEqual(5f, DemoLayout.RecipeX(5, 6, 2f));
            Assert.AreEqual(0f, DemoLayout.RecipeX(1, 3, 2f));
        }

        [Test]
        public void TheCrowdIsAJitteredGridWithNoOverlaps()
        {
            var crowd = DemoLayout.Crowd(8, 6, 1.5f, 7);
            Assert.AreEqual(48, crowd.Count);
            for (var i = 0; i < crowd.Count; i++)
            {
                Assert.That(crowd[i].YawDegrees, Is.InRange(0f, 360f));
                Assert.That(crowd[i].Scale, Is.InRange(0.85f, 1.15f));
                Assert.That(Math.Abs(crowd[i].X), Is.LessThanOrEqualTo((3.5f + 0.25f) * 1.5f + 1e-4f));
                Assert.That(crowd[i].Z, Is.InRange(-(5.25f * 1.5f) - 1e-4f, 0.25f * 1.5f + 1e-4f));
                for (var j = 0; j < i; j++)
                {
                    var dx = crowd[i].X - crowd[j].X;
                    var dz = crowd[i].Z - crowd[j].Z;
                    Assert.That(Math.Sqrt(dx * dx + dz * dz), Is.GreaterThanOrEqualTo(0.5 * 1.5 - 1e-4), $"members {j} and {i} overlap");
                }
            }
            var yaws = crowd.Select(s => s.YawDegrees).ToArray();
            Assert.That(yaws.Max() - yaws.Min(), Is.GreaterThan(180f), "members face every way");
        }

        [Test]
        public void TheSameSeedGivesTheSameCrowd()
        {
            var a = DemoLayout.Crowd(4, 4, 2f, 3);
            Assert.AreEqual(a.Select(s => s.X).ToArray(), DemoLayout.Crowd(4, 4, 2f, 3).Select(s => s.X).ToArray());
            Assert.AreNotEqual(a.Select(s => s.X).ToArray(), DemoLayout.Crowd(4, 4, 2f, 4).Select(s => s.X).ToArray());
        }

        [Test]
        public void ABadCrowdSizeSaysWhatIsWrong()
        {
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => DemoLayout.Crowd(0, 3, 1f, 1));
            StringAssert.Contains("at least one column", e.Message);
            Assert.Throws<ArgumentOutOfRangeException>(() => DemoLayout.Crowd(2, 2, 0f, 1));
        }
    }
}

namespace GPUAnimBaker.Samples.Demo.Tests
{
    [TestFixture]
    public class DemoAssetsTests
    {
        static string[] AllPaths()
        {
            var paths = new List<string> { DemoAssets.Mesh, DemoAssets.Clip, DemoAssets.Scene };
            foreach (var name in new[] { "Creature", "CreatureTrail", DemoShaderGraph.SourceName })
            {
                paths.Add(DemoAssets.SourcePrefab(name));
                paths.Add(DemoAssets.SourceMaterial(name));
            }
            var recipes = DemoLayout.Recipes();
            for (var i = 0; i < recipes.Length; i++) paths.Add(DemoAssets.LookMaterial(i, recipes[i]));
            return paths.ToArray();
        }

        [Test]
        public void EveryAssetHasItsOwnPathInTheDemoFolder()
        {
            var paths = AllPaths();
            Assert.AreEqual(paths.Length, paths.Distinct().Count());
            foreach (var path in paths)
            {
                StringAssert.StartsWith(DemoAssets.Folder + "/", path);
                Assert.IsFalse(path.Substring(DemoAssets.Folder.Length + 1).Contains("/"), path);
            }
            // The bakes write into folders named after the source prefabs: no demo asset is inside one.
            Assert.That(paths, Has.None.StartsWith(DemoAssets.Folder + "/Creature/"));
            Assert.That(paths, Has.None.StartsWith(DemoAssets.Folder + "/CreatureTrail/"));
            Assert.That(paths, Has.None.StartsWith(DemoAssets.Folder + "/" + DemoShaderGraph.SourceName + "/"));
        }

        [Test]
        public void TheClipIsNamedAfterItsFile()
        {
            // Unity 6 warns when a main asset's name differs from its file, and its fix renames the clip.
            Assert.AreEqual(DemoCreature.ClipName, DemoAssets.NameOf(DemoAssets.Clip));
            Assert.AreEqual("Creature_Mesh", DemoAssets.NameOf(DemoAssets.Mesh));
            Assert.AreEqual("CreatureTrail_Look3_TrailSkip", DemoAssets.NameOf(DemoAssets.LookMaterial(2, DemoLayout.Recipes()[2])));
            Assert.AreEqual("a.b", DemoAssets.NameOf("Assets/x/a.b.mat"));
        }

        [Test]
        public void TheDemoWritesOnlyOverItsOwnAssets()
        {
            var mine = new[] { "Other", DemoAssets.Label };
            Assert.IsNull(DemoAssets.Refusal(DemoAssets.Mesh, null, "Mesh", null), "nothing there");
            Assert.IsNull(DemoAssets.Refusal(DemoAssets.Mesh, "Mesh", "Mesh", mine), "the demo's own mesh");
            var otherType = DemoAssets.Refusal(DemoAssets.Mesh, "Texture2D", "Mesh", mine);
            StringAssert.Contains(DemoAssets.Mesh, otherType);
            StringAssert.Contains("holds a Texture2D", otherType);
            var unlabeled = DemoAssets.Refusal(DemoAssets.Clip, "AnimationClip", "AnimationClip", new[] { "Other" });
            StringAssert.Contains("did not make", unlabeled);
            StringAssert.Contains("move or rename it", unlabeled);
            Assert.IsNotNull(DemoAssets.Refusal(DemoAssets.Clip, "AnimationClip", "AnimationClip", null));
        }
    }
}
