/* heli_ref_binding.h - the generated helicopter's parameter block mapped onto the hand-written
 * reference's, field by field (by name, not by layout), for the tests that compare the two. Kept
 * out of helicopter_ref.h so that the reference does not depend on anything generated. */
#ifndef HELI_REF_BINDING_H
#define HELI_REF_BINDING_H

#include "helicopter.h"
#include "helicopter_ref.h"

static inline heli_ref_params heli_ref_params_of(const helicopter_params *g)
{
    heli_ref_params q;
    q.La = g->La;
    q.Lh = g->Lh;
    q.Lw = g->Lw;
    q.m_f = g->m_f;
    q.m_b = g->m_b;
    q.m_c = g->m_c;
    q.g = g->g;
    return q;
}

#endif
