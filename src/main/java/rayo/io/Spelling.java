package rayo.io;

import java.util.Collection;
import java.util.Locale;

/**
 * "Did you mean …?" for misspelt keys and names: the candidate closest to a word by edit
 * distance, when it is close enough to be a likely typo.
 */
final class Spelling {

    private Spelling() {
    }

    /**
     * The candidate at the smallest Levenshtein distance from {@code word} (ignoring case),
     * if that distance is at most 3 and at most half the word's length; otherwise null.
     * Ties go to the earlier candidate.
     */
    static String closest(String word, Collection<String> candidates) {
        String best = null;
        int bestDistance = Integer.MAX_VALUE;
        String w = word.toLowerCase(Locale.ROOT);
        for (String candidate : candidates) {
            int d = distance(w, candidate.toLowerCase(Locale.ROOT));
            if (d < bestDistance) {
                best = candidate;
                bestDistance = d;
            }
        }
        return bestDistance <= 3 && 2 * bestDistance <= word.length() ? best : null;
    }

    /** The Levenshtein distance: insertions, deletions and substitutions, one row at a time. */
    static int distance(String a, String b) {
        int[] previous = new int[b.length() + 1];
        int[] current = new int[b.length() + 1];
        for (int j = 0; j <= b.length(); j++) {
            previous[j] = j;
        }
        for (int i = 1; i <= a.length(); i++) {
            current[0] = i;
            for (int j = 1; j <= b.length(); j++) {
                int substitute = previous[j - 1] + (a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1);
                current[j] = Math.min(substitute, Math.min(previous[j], current[j - 1]) + 1);
            }
            int[] swap = previous;
            previous = current;
            current = swap;
        }
        return previous[b.length()];
    }
}
