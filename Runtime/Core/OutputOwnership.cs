using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>What a bake does at each target path.</summary>
    internal enum OutputAction
    {
        /// <summary>No file there: create the asset.</summary>
        Create,
        /// <summary>The bake's own asset from an earlier bake: update it in place, keeping its GUID.</summary>
        Update
    }

    /// <summary>The decision for every target of a bake, and earlier outputs the bake no longer makes.</summary>
    internal sealed class OwnershipPlan
    {
        public readonly Dictionary<string, OutputAction> Actions = new Dictionary<string, OutputAction>(StringComparer.OrdinalIgnoreCase);

        /// <summary>Paths of earlier outputs that still hold the recorded asset and that this bake does not write (settings changed).</summary>
        public readonly List<string> Stale = new List<string>();
    }

    /// <summary>
    /// Re-bake ownership: a bake updates the assets it created and never overwrites a file it did not.
    /// </summary>
    internal static class OutputOwnership
    {
        /// <summary>
        /// Decides every target. <paramref name="guidAt"/> gives the GUID of the asset at a path, "" for a
        /// file Unity has not imported, or null when there is no file. <paramref name="ledger"/> is the
        /// record in the data asset at <paramref name="dataPath"/>, or null when there is none. It is
        /// trusted only when it lists the data asset itself. Throws, naming the file, when a target holds
        /// a file this source's bakes did not create; nothing is written then.
        /// </summary>
        public static OwnershipPlan Check(string sourcePath, string sourceGuid, IList<OutputAsset> targets, string dataPath,
            BakeLedger ledger, Func<string, string> guidAt)
        {
            if (ledger != null && !ledger.Owns(dataPath, guidAt(dataPath))) ledger = null;
            if (ledger != null && ledger.SourceGuid != sourceGuid)
                throw new BakeException(dataPath,
                    $"belongs to a bake of '{ledger.SourcePath}', not of '{sourcePath}'; it was left untouched. " +
                    "Bake that source instead, or move one of the two sources so their output folders differ");

            var plan = new OwnershipPlan();
            var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            foreach (var target in targets)
            {
                if (!seen.Add(target.Path))
                    throw new BakeException(target.Path, "two outputs of the bake would share this path; rename a clip or material");
                var guid = guidAt(target.Path);
                if (guid == null) plan.Actions[target.Path] = OutputAction.Create;
                else if (ledger != null && ledger.Owns(target.Path, guid)) plan.Actions[target.Path] = OutputAction.Update;
                else
                    throw new BakeException(target.Path,
                        $"exists and was not made by a bake of '{sourcePath}'; it was left untouched and nothing was written. " +
                        "Move or rename that file (or delete it if it is not needed), then bake again");
            }

            if (ledger != null)
                for (var i = 0; i < ledger.Paths.Count; i++)
                {
                    var path = ledger.Paths[i];
                    if (!seen.Contains(path) && guidAt(path) == ledger.Guids[i]) plan.Stale.Add(path);
                }
            return plan;
        }
    }
}
