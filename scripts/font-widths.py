#!/usr/bin/env python3
# Prints the DejaVu Sans advance widths that crates/fuzzynav-draw/src/metrics.rs
# holds (no fontTools needed: reads the cmap and hmtx tables by hand).
#   python3 scripts/font-widths.py > /tmp/metrics.rs
import struct,sys
def tables(d):
    n=struct.unpack('>H',d[4:6])[0]; t={}
    for i in range(n):
        tag,_,off,ln=struct.unpack('>4sIII',d[12+16*i:28+16*i]); t[tag.decode()]=(off,ln)
    return t
def load(p):
    d=open(p,'rb').read(); t=tables(d)
    upem=struct.unpack('>H',d[t['head'][0]+18:t['head'][0]+20])[0]
    nh=struct.unpack('>H',d[t['hhea'][0]+34:t['hhea'][0]+36])[0]
    ho=t['hmtx'][0]; adv=[struct.unpack('>H',d[ho+4*i:ho+4*i+2])[0] for i in range(nh)]
    co=t['cmap'][0]; n=struct.unpack('>H',d[co+2:co+4])[0]; sub=None
    for i in range(n):
        pid,eid,off=struct.unpack('>HHI',d[co+4+8*i:co+12+8*i])
        if pid==3 and eid==1: sub=co+off
    fmt,ln=struct.unpack('>HH',d[sub:sub+4]); assert fmt==4
    seg=struct.unpack('>H',d[sub+6:sub+8])[0]//2
    ends=struct.unpack('>%dH'%seg,d[sub+14:sub+14+2*seg]); p=sub+16+2*seg
    starts=struct.unpack('>%dH'%seg,d[p:p+2*seg]); p+=2*seg
    deltas=struct.unpack('>%dh'%seg,d[p:p+2*seg]); p+=2*seg
    ro=p; ranges=struct.unpack('>%dH'%seg,d[p:p+2*seg])
    def gid(c):
        for i in range(seg):
            if starts[i]<=c<=ends[i]:
                if ranges[i]==0: return (c+deltas[i])&0xffff
                a=ro+2*i+ranges[i]+2*(c-starts[i]); g=struct.unpack('>H',d[a:a+2])[0]
                return (g+deltas[i])&0xffff if g else 0
        return 0
    def w(c):
        g=gid(c); return adv[min(g,nh-1)]/upem
    return w
extra="ωθφγμπτσαβ·−×°±≤≥→…✓⚠"
for name,p in [('REGULAR','DejaVuSans.ttf'),('BOLD','DejaVuSans-Bold.ttf')]:
    w=load('/usr/share/fonts/truetype/dejavu/'+p)
    print('/// Advance widths (em) of DejaVu Sans%s for U+0020..=U+007E.'%(' Bold' if name=='BOLD' else ''))
    print('pub(crate) const %s_ASCII: [f32; 95] = ['%name)
    print(', '.join('%.4f'%w(c) for c in range(32,127)))
    print('];')
    print('/// Advance widths (em) of the non-ASCII letters the figures use.')
    print('pub(crate) const %s_EXTRA: [(char, f32); %d] = ['%(name,len(extra)))
    print(', '.join("('%s', %.4f)"%(ch,w(ord(ch))) for ch in extra))
    print('];')
