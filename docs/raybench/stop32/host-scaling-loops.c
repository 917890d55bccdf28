#include <immintrin.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static double now(){struct timespec t;clock_gettime(CLOCK_MONOTONIC,&t);return t.tv_sec+t.tv_nsec*1e-9;}
static long N=400000000;
static int mode;
static volatile double sink;
void* work(void*a){
  if(mode==0){ /* FP throughput: 10 independent FMA chains, 8 floats each */
    __m256 acc[10]; for(int i=0;i<10;i++) acc[i]=_mm256_set1_ps(i*0.1f);
    __m256 m=_mm256_set1_ps(0.9999f), c=_mm256_set1_ps(0.0001f);
    for(long k=0;k<N/10;k++){ for(int i=0;i<10;i++) acc[i]=_mm256_fmadd_ps(acc[i],m,c);}
    float s=0; for(int i=0;i<10;i++){float f[8];_mm256_storeu_ps(f,acc[i]);s+=f[0];} sink=s;
  } else if(mode==1){ /* latency: one dependent FMA chain */
    __m256 acc=_mm256_set1_ps(0.5f), m=_mm256_set1_ps(0.9999f), c=_mm256_set1_ps(0.0001f);
    for(long k=0;k<N/10;k++) acc=_mm256_fmadd_ps(acc,m,c);
    float f[8];_mm256_storeu_ps(f,acc); sink=f[0];
  } else { /* integer ALU throughput: 4 independent add/xor chains */
    unsigned long a0=1,a1=2,a2=3,a3=4;
    for(long k=0;k<N;k++){a0=a0*3+k;a1^=a1>>3^k;a2+=a2<<1^k;a3=(a3+k)^(a3>>5);}
    sink=(double)(a0^a1^a2^a3);
  }
  return 0;
}
int main(int c,char**v){mode=atoi(v[1]);
  for(int r=0;r<3;r++){
  double t0=now(); work(0); double t1=now()-t0;
  pthread_t th[2]; t0=now(); for(int i=0;i<2;i++)pthread_create(&th[i],0,work,0); for(int i=0;i<2;i++)pthread_join(th[i],0); double t2=now()-t0;
  printf("mode %d: 1T %.3f s, 2T (twice the work) %.3f s, scaling %.2f\n",mode,t1,t2,2*t1/t2);}
}
